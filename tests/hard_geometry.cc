// Hard cases of the geometry: a thick pad pulled almost along a steep shaft
// (Type III at 85 degrees, h = 15 nm) and a very flexible strip (h = 5 nm).

#include "hard_cases.h"

int main()
{
  testing::hard_case("III-85-h15",
                     {"Loading/Type=III", "Loading/Shaft angle=85", "Geometry/Height=15"});
  testing::hard_case("h5", {"Geometry/Height=5", "Mesh/Cells along length=120"});
}
