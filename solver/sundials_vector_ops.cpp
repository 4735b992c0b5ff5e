// Vector operations for SUNDIALS' serial N_Vector compiled with the project's flags (see
// sundials_util.hpp, useFastSerialOps). The element-wise operations do, element by element, the
// same floating-point operations in the same order as SUNDIALS 6.4's nvector_serial (including its
// special cases of N_VLinearSum, which round differently: a (x + y) is not a x + a y), so their
// results are bitwise equal to the library's; this file is compiled with -ffp-contract=off
// (solver/CMakeLists.txt) so that no multiply-add is fused. What changes is speed: the library is
// built for the baseline x86-64 (scalar SSE2 code here), these loops are vectorised for the build
// machine, and the fused operations (linear combination, scale-add-multi) make one pass over
// memory instead of one per vector; the linear combination does, element by element, what the
// library's generic N_VLinearCombination did (the serial vector's fused operations are off by
// default: z = c0 x0, then z += ci xi in order), also for two vectors. The one reduction, the weighted sum of squares behind
// N_VWrmsNorm, is summed in 16 interleaved partial sums (a fixed order, independent of alignment)
// instead of one serial chain: equal to the library's to rounding (a few ulps), not bitwise.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nvector/nvector_serial.h>

#include "solver/sundials_util.hpp"

namespace heavesim::sundials {
namespace {

inline double* data(N_Vector v) { return NV_DATA_S(v); }
inline long length(N_Vector v) { return NV_LENGTH_S(v); }

void linearSum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const long n = length(x);
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  // z = a x + b y with the library's special cases, each of which rounds as written
  if (b == 1.0 && z == y) {  // y += a x
    if (a == 1.0)
      for (long i = 0; i < n; ++i) zd[i] += xd[i];
    else if (a == -1.0)
      for (long i = 0; i < n; ++i) zd[i] -= xd[i];
    else
      for (long i = 0; i < n; ++i) zd[i] += a * xd[i];
    return;
  }
  if (a == 1.0 && z == x) {  // x += b y
    if (b == 1.0)
      for (long i = 0; i < n; ++i) zd[i] += yd[i];
    else if (b == -1.0)
      for (long i = 0; i < n; ++i) zd[i] -= yd[i];
    else
      for (long i = 0; i < n; ++i) zd[i] += b * yd[i];
    return;
  }
  if (a == 1.0 && b == 1.0) {
    for (long i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    return;
  }
  if (a == 1.0 && b == -1.0) {
    for (long i = 0; i < n; ++i) zd[i] = xd[i] - yd[i];
    return;
  }
  if (a == -1.0 && b == 1.0) {
    for (long i = 0; i < n; ++i) zd[i] = yd[i] - xd[i];
    return;
  }
  if (a == 1.0) {  // z = b y + x
    for (long i = 0; i < n; ++i) zd[i] = b * yd[i] + xd[i];
    return;
  }
  if (b == 1.0) {  // z = a x + y
    for (long i = 0; i < n; ++i) zd[i] = a * xd[i] + yd[i];
    return;
  }
  if (a == -1.0) {  // z = b y - x
    for (long i = 0; i < n; ++i) zd[i] = b * yd[i] - xd[i];
    return;
  }
  if (b == -1.0) {  // z = a x - y
    for (long i = 0; i < n; ++i) zd[i] = a * xd[i] - yd[i];
    return;
  }
  if (a == b) {
    for (long i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (a == -b) {
    for (long i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  for (long i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

void constant(double c, N_Vector z) {
  const long n = length(z);
  double* zd = data(z);
  for (long i = 0; i < n; ++i) zd[i] = c;
}

void prod(N_Vector x, N_Vector y, N_Vector z) {
  const long n = length(x);
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  for (long i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void div(N_Vector x, N_Vector y, N_Vector z) {
  const long n = length(x);
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  for (long i = 0; i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale(double c, N_Vector x, N_Vector z) {
  // the library's copy (c = 1) and negation (c = -1) are c x exactly
  const long n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  for (long i = 0; i < n; ++i) zd[i] = c * xd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const long n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  for (long i = 0; i < n; ++i) zd[i] = std::abs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const long n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  for (long i = 0; i < n; ++i) zd[i] = 1.0 / xd[i];
}

void addConst(N_Vector x, double b, N_Vector z) {
  const long n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  for (long i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

double weightedSquareSum(N_Vector x, N_Vector w) {
  constexpr int kLanes = 16;
  const long n = length(x);
  const double* xd = data(x);
  const double* wd = data(w);
  double s[kLanes] = {};
  long i = 0;
  for (; i + kLanes <= n; i += kLanes)
    for (int k = 0; k < kLanes; ++k) {
      const double p = xd[i + k] * wd[i + k];
      s[k] += p * p;
    }
  for (int k = 0; i < n; ++i, ++k) {
    const double p = xd[i] * wd[i];
    s[k] += p * p;
  }
  for (int width = kLanes / 2; width > 0; width /= 2)
    for (int k = 0; k < width; ++k) s[k] += s[k + width];
  return s[0];
}

double wrmsNorm(N_Vector x, N_Vector w) {
  const double m = weightedSquareSum(x, w) / static_cast<double>(length(x));
  return m <= 0.0 ? 0.0 : std::sqrt(m);
}

double maxNorm(N_Vector x) {  // a maximum: exact in any order
  const long n = length(x);
  const double* xd = data(x);
  double m = 0.0;
  for (long i = 0; i < n; ++i) m = std::max(m, std::abs(xd[i]));
  return m;
}

int linearCombination(int nvec, double* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  if (nvec == 1) {
    scale(c[0], X[0], z);
    return 0;
  }
  const long n = length(z);
  double* zd = data(z);
  // per element the library's sequence: z = c0 x0 (or z *= c0, or z as it is if X[0] is z and
  // c0 = 1), then z += ci xi for i = 1.. in order; here in one pass over the elements
  const bool keep = X[0] == z && c[0] == 1.0;
  const double* x0 = data(X[0]);
  constexpr int kMax = 16;
  bool aliased = false;  // z among X[1..]: only the library's pass by pass is the same then
  for (int k = 1; k < nvec; ++k) aliased = aliased || X[k] == z;
  if (nvec <= kMax && !aliased) {
    const double* xs[kMax];
    for (int k = 1; k < nvec; ++k) xs[k] = data(X[k]);
    // chunks of kChunk elements, the vectors in the inner loop (one vector register per chunk)
    constexpr long kChunk = 8;
    long j0 = 0;
    for (; j0 + kChunk <= n; j0 += kChunk) {
      double acc[kChunk];
      if (keep)
        for (long l = 0; l < kChunk; ++l) acc[l] = zd[j0 + l];
      else
        for (long l = 0; l < kChunk; ++l) acc[l] = c[0] * x0[j0 + l];
      for (int k = 1; k < nvec; ++k) {
        const double ck = c[k];
        const double* xk = xs[k] + j0;
        for (long l = 0; l < kChunk; ++l) acc[l] += ck * xk[l];
      }
      for (long l = 0; l < kChunk; ++l) zd[j0 + l] = acc[l];
    }
    for (long j = j0; j < n; ++j) {
      double acc = keep ? zd[j] : c[0] * x0[j];
      for (int k = 1; k < nvec; ++k) acc += c[k] * xs[k][j];
      zd[j] = acc;
    }
    return 0;
  }
  if (!keep)
    for (long j = 0; j < n; ++j) zd[j] = c[0] * x0[j];
  for (int k = 1; k < nvec; ++k) {
    const double* xd = data(X[k]);
    for (long j = 0; j < n; ++j) zd[j] += c[k] * xd[j];
  }
  return 0;
}

int scaleAddMulti(int nvec, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  // Z[i] = a[i] x + Y[i] (in place: Y[i] += a[i] x): the library's special cases of N_VLinearSum
  // for nvec = 1 (a = +-1) round alike
  const long n = length(x);
  const double* xd = data(x);
  for (int i = 0; i < nvec; ++i) {
    const double* yd = data(Y[i]);
    double* zd = data(Z[i]);
    const double ai = a[i];
    for (long j = 0; j < n; ++j) zd[j] = ai * xd[j] + yd[j];
  }
  return 0;
}

}  // namespace

void useFastSerialOps(N_Vector v) {
  if (N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL) throw std::invalid_argument("useFastSerialOps: not a serial N_Vector");
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linearSum;
  ops->nvconst = constant;
  ops->nvprod = prod;
  ops->nvdiv = div;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = addConst;
  ops->nvmaxnorm = maxNorm;
  ops->nvmaxnormlocal = maxNorm;
  ops->nvwrmsnorm = wrmsNorm;
  ops->nvwsqrsumlocal = weightedSquareSum;
  ops->nvlinearcombination = linearCombination;
  ops->nvscaleaddmulti = scaleAddMulti;
}

}  // namespace heavesim::sundials
