// Hard cases of the geometry: a thick pad pulled almost along a steep shaft
// (Type III at 85 degrees, h = 15 nm) and a very flexible strip (h = 5 nm),
// pulled at 30 degrees: at the suite's 90 degrees its sliding pad either
// slides on into the snap-off or arrests and re-attaches first, depending on
// how far past the fold the continuation starts, and alpha* then differs by
// 0.2 degrees between step limits (doc/verification.md, "still not robust").

#include "hard_cases.h"

int main()
{
  testing::hard_case("III-85-h15",
                     {"Loading/Type=III", "Loading/Shaft angle=85", "Geometry/Height=15"});
  testing::hard_case("h5",
                     {"Geometry/Height=5", "Mesh/Cells along length=120", "Loading/Peeling angle=30"});
}
