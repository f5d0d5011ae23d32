#pragma once

#include <cmath>

namespace shutter {

namespace detail {

template <class F>
double simpson_refine(const F& f, double a, double b, double fa, double fm, double fb,
                      double whole, double tolerance, int depth) {
  const double m = 0.5 * (a + b);
  const double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6 * (fa + 4 * flm + fm);
  const double right = (b - m) / 6 * (fm + 4 * frm + fb);
  const double delta = left + right - whole;
  // Richardson's estimate of the error is |delta| / 15 for smooth f; coverage has kinks where
  // an edge enters or leaves the pixel, where it is too hopeful, so accept only |delta| <= tol.
  if (depth <= 0 || std::abs(delta) <= tolerance) return left + right + delta / 15;
  return simpson_refine(f, a, m, fa, flm, fm, left, tolerance / 2, depth - 1) +
         simpson_refine(f, m, b, fm, frm, fb, right, tolerance / 2, depth - 1);
}

}  // namespace detail

// ∫_a^b f by adaptive Simpson quadrature to an absolute tolerance (checked by the difference
// of one and two Simpson steps, split evenly over the panels). It starts from `panels` equal panels: the caller
// makes them fine enough that no feature of f can fall between three nodes unseen, which an
// error estimate alone cannot promise.
template <class F>
double integrate_adaptive(const F& f, double a, double b, double tolerance, int panels) {
  // Coverage is only C¹ where an edge sweeps a pixel corner, where no local estimate is a
  // bound; a safety factor of 4 keeps the total within `tolerance` (tests/exact_renderer_test
  // checks frames at 1e-5 against frames at 1e-10).
  tolerance /= 4;
  double total = 0;
  const double width = (b - a) / panels;
  double x0 = a, f0 = f(a);
  for (int i = 0; i < panels; ++i) {
    const double x1 = i + 1 == panels ? b : a + (i + 1) * width;
    const double xm = 0.5 * (x0 + x1);
    const double fm = f(xm), f1 = f(x1);
    if (f0 == fm && fm == f1) {
      // Three equal nodes, with no feature between them unseen: f is constant here (a pixel
      // no spoke reaches, or one wholly inside a spoke), and refining would only confirm it.
      total += (x1 - x0) * f0;
    } else {
      const double whole = (x1 - x0) / 6 * (f0 + 4 * fm + f1);
      total += detail::simpson_refine(f, x0, x1, f0, fm, f1, whole, tolerance / panels, 24);
    }
    x0 = x1;
    f0 = f1;
  }
  return total;
}

}  // namespace shutter
