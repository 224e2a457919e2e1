granbox_add_test(NAME core_test SOURCES core_test.cpp LIBS granbox_core granbox_measure)
granbox_add_test(NAME snapshot_io_test SOURCES snapshot_io_test.cpp LIBS granbox_output granbox_app)
granbox_add_test(NAME runaway_test SOURCES runaway_test.cpp LIBS granbox_app)
granbox_add_test(NAME layering_test SOURCES layering_test.cpp)
