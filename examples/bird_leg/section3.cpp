#include "examples/bird_leg/bird_leg.h"
namespace sinew::bird_leg {
void section3(Report& r) { (void)r; }
}  // namespace sinew::bird_leg
