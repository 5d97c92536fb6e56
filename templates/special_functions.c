/* Special functions shared by generated C and the generator's interpreter.
 * Valid C99 and C++: the generator embeds this text in modules that need it and
 * compiles the same text into its interpreter, so both evaluate identically. */

/* d^order/dx^order of sinc(x) = sin(x)/x, exact at and near x = 0.
 * Near 0 the closed form cancels catastrophically, so |x| < 1 uses the Taylor
 * series sinc(x) = sum_n (-1)^n x^(2n) / (2n+1)!, differentiated term by term:
 * d^k/dx^k x^(2n)/(2n+1)! = x^(2n-k) / ((2n+1) (2n-k)!).
 * Elsewhere, differentiating x*sinc(x) = sin(x) k times gives the stable
 * recursion s_k = (sin^(k)(x) - k s_(k-1)) / x. */
static double rumex_sinc_derivative(int order, double x)
{
  if (fabs(x) < 1.0) {
    double sum = 0.0;
    int n;
    for (n = (order + 1) / 2; n < (order + 1) / 2 + 20; ++n) {
      int power = 2 * n - order;
      double term = 1.0 / (double)(2 * n + 1);
      int i;
      for (i = 1; i <= power; ++i) {
        term *= x / (double)i; /* x^power / power! */
      }
      sum += (n % 2 == 0) ? term : -term;
    }
    return sum;
  } else {
    double s = sin(x) / x;
    int k;
    for (k = 1; k <= order; ++k) {
      double sin_k; /* k-th derivative of sin at x */
      switch (k % 4) {
        case 0: sin_k = sin(x); break;
        case 1: sin_k = cos(x); break;
        case 2: sin_k = -sin(x); break;
        default: sin_k = -cos(x); break;
      }
      s = (sin_k - (double)k * s) / x;
    }
    return s;
  }
}
