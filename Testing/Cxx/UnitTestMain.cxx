// Catch2 main for the numerical unit tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
