// Hard cases of the material: a strip 100 times stiffer, and one 100 times
// softer. The soft strip stretches threefold before it lets go, so its pull
// may go to 3000 nm; its sticking penalty keeps the rule 100 E / 1 nm
// (model.md §4), 2 GPa/nm. Its pad slips as a whole now and then (a few
// hundred aJ released each time), which the continuation must pass.

#include "hard_cases.h"

#include <algorithm>

int main()
{
  testing::hard_case("E-x100", {"Material/Young's modulus=200"});
  const auto soft = testing::hard_case("E-div100",
                                       {"Material/Young's modulus=0.02",
                                        "Friction/Penalty=2",
                                        "Loading/Maximum displacement=3000"});
  const auto passed = std::count_if(soft.jumps.begin(), soft.jumps.end(),
                                    [](const spatula::Jump &j) { return !j.limit_point(); });
  testing::check(soft.events.d && soft.events.d->ubar > 400. && passed > 10,
                 "E-div100: the soft strip is pulled hundreds of nm and passes many slips of "
                 "its pad before it lets go",
                 testing::values(soft.events.d ? soft.events.d->ubar : 0.,
                                 passed));
}
