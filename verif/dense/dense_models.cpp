// The verilated elas_dense models live in this library (elas_vdense), shared
// by the tests and elas-rtl-bench so that each is compiled once.
#include "Velas_dense128.h"
#include "Velas_dense64.h"
