// Translation unit so that granbox_measure is a real library; measurements live in headers
// and .cpp files beside this one.
namespace granbox {}
