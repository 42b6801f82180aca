// The one translation unit that holds Catch2's main(); every other tests/*.cpp holds test cases.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
