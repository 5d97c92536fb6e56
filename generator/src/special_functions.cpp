// The interpreter's copy of templates/special_functions.c: the very same text
// the emitter puts into generated modules, compiled here outside rumex::gen so
// that sin, cos and fabs mean the <math.h> functions, not the symbolic ones.
#include <cmath>

namespace {
using std::cos;
using std::fabs;
using std::sin;
#include "special_functions.c"
}  // namespace

namespace rumex::gen::detail {
double sinc_derivative_value(int order, double x) { return rumex_sinc_derivative(order, x); }
}  // namespace rumex::gen::detail
