// The one translation unit that compiles Catch2's main (the single header is
// slow to compile; every test executable links this object).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
