// The verilated elas_support models live in this library (elas_vsupport),
// shared by the tests and elas-rtl-bench so that each is compiled once.
#include "Vsupport128.h"
#include "Vsupport64.h"
