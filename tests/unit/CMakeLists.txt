granbox_add_test(NAME core_test SOURCES core_test.cpp LIBS granbox_core granbox_measure)
