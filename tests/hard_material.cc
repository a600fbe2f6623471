// Hard cases of the material: a strip 100 times stiffer.

#include "hard_cases.h"

int main()
{
  testing::hard_case("E-x100", {"Material/Young's modulus=200"});
}
