// Hard cases of the material and the friction law: a strip 100 times
// stiffer, and friction coefficient 1.

#include "hard_cases.h"

int main()
{
  testing::hard_case("E-x100", {"Material/Young's modulus=200"});
  testing::hard_case("mu-1", {"Friction/Coefficient=1"});
}
