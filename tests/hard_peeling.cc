// Hard cases of the load path: the pad peels at once (Type I at 90 degrees),
// and a first load step far too large, which must be cut, not fail.

#include "hard_cases.h"

int main()
{
  testing::hard_case("I-90", {"Loading/Peeling angle=90"});

  const auto big = testing::hard_case("first-step-50nm",
                                      {"Loading/Peeling angle=30", "Step control/Initial step=50"},
                                      100., 50.);
  testing::check(big.n_step_cuts > 0 && big.records.size() > 1 && big.records[1].ubar < 50.,
                 "first-step-50nm: the 50 nm first step is cut",
                 testing::values(big.n_step_cuts, big.records.size() > 1 ? big.records[1].ubar : 0.));
}
