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
    /* 20 terms, each x^power / power! from the one before: the NMPC's
     * arguments sit in this branch, so it is hot (an inner loop per term
     * made it 5 % of a whole NMPC solve). */
    const int first = (order + 1) / 2;
    int power = 2 * first - order; /* 0 or 1 */
    double scaled = power == 0 ? 1.0 : x; /* x^power / power! */
    double sum = 0.0;
    int n;
    for (n = first; n < first + 20; ++n) {
      const double term = scaled / (double)(2 * n + 1);
      sum += (n % 2 == 0) ? term : -term;
      scaled *= x * x / ((double)(power + 1) * (double)(power + 2));
      power += 2;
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
