#include <catch2/catch.hpp>
#include "rmdf/segment.hpp"
TEST_CASE("placeholder compile") { REQUIRE(true); }
