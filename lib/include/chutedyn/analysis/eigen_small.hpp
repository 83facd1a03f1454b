// Eigenvalues and eigenvectors of a small real square matrix, without heap
// and without a path to it: Eigen's EigenSolver, even at fixed size,
// instantiates its blocked Householder code whose stack buffers fall back
// to malloc/free beyond a size limit (never reached at 8 x 8, but linked
// in: the flight-software object check refuses it).
//
// The method (Golub and Van Loan, ch. 7): reduction to upper Hessenberg
// form by Householder reflections, then the QR iteration in complex
// arithmetic with Wilkinson shifts and deflation (one shift per step, no
// double-shift bookkeeping: at N <= 12 the cost does not matter), and
// each eigenvector as the null vector of A - lambda I by Gaussian
// elimination with complete pivoting.
#ifndef CHUTEDYN_EIGEN_SMALL_HPP
#define CHUTEDYN_EIGEN_SMALL_HPP

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "chutedyn/core/status.hpp"

namespace chutedyn {

template <typename Scalar, int N>
struct SmallEigen {
  std::complex<Scalar> values[N];
  // Column k: the eigenvector of values[k], largest entry 1.
  Eigen::Matrix<std::complex<Scalar>, N, N> vectors;
};

namespace detail {

template <typename Scalar>
Scalar abs1(const std::complex<Scalar>& z) {
  return std::abs(z.real()) + std::abs(z.imag());
}

// Null vector of m (singular to rounding) by complete pivoting: the last
// pivot is the one that vanishes; its unknown is set to 1.
template <typename Scalar, int N>
void null_vector(Eigen::Matrix<std::complex<Scalar>, N, N> m,
                 Eigen::Matrix<std::complex<Scalar>, N, 1>& x) {
  using C = std::complex<Scalar>;
  int col_of[N];
  for (int i = 0; i < N; ++i)
    col_of[i] = i;
  Scalar scale = 0;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j)
      scale = std::max(scale, abs1(m(i, j)));
  const Scalar tiny = std::numeric_limits<Scalar>::epsilon() * std::max(scale, Scalar(1e-30));
  int rank = N;
  for (int k = 0; k < N; ++k) {
    int pr = k, pc = k;
    Scalar best = -1;
    for (int i = k; i < N; ++i)
      for (int j = k; j < N; ++j)
        if (abs1(m(i, j)) > best) {
          best = abs1(m(i, j));
          pr = i;
          pc = j;
        }
    m.row(k).swap(m.row(pr));
    m.col(k).swap(m.col(pc));
    const int t = col_of[k];
    col_of[k] = col_of[pc];
    col_of[pc] = t;
    if (best <= tiny) {  // the rest is zero to rounding
      rank = k;
      break;
    }
    for (int i = k + 1; i < N; ++i) {
      const C f = m(i, k) / m(k, k);
      for (int j = k; j < N; ++j)
        m(i, j) -= f * m(k, j);
    }
  }
  if (rank == N) rank = N - 1;  // lambda is an eigenvalue: the last pivot is its rounding
  Eigen::Matrix<C, N, 1> y = Eigen::Matrix<C, N, 1>::Zero();
  y(rank) = C(1);
  for (int i = rank - 1; i >= 0; --i) {
    C s(0);
    for (int j = i + 1; j <= rank; ++j)
      s += m(i, j) * y(j);
    y(i) = -s / m(i, i);
  }
  Scalar largest = 0;
  int at = 0;
  for (int i = 0; i < N; ++i) {
    x(col_of[i]) = y(i);
    if (abs1(y(i)) > largest) {
      largest = abs1(y(i));
      at = col_of[i];
    }
  }
  x /= x(at);
}

}  // namespace detail

// Fails with eigenvalues_not_converged if a is not finite or the QR
// iteration has not deflated within 30 steps per eigenvalue.
template <typename Scalar, int N>
Status small_eigen(const Eigen::Matrix<Scalar, N, N>& a, SmallEigen<Scalar, N>& out) {
  using C = std::complex<Scalar>;
  using detail::abs1;
  if (!std::isfinite(a.sum())) return Status::eigenvalues_not_converged;
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();

  // Hessenberg form by Householder reflections (similarity transforms).
  Eigen::Matrix<Scalar, N, N> h = a;
  for (int k = 0; k < N - 2; ++k) {
    Scalar norm2 = 0;
    for (int i = k + 1; i < N; ++i)
      norm2 += h(i, k) * h(i, k);
    if (!(norm2 > Scalar(0))) continue;
    const Scalar alpha = h(k + 1, k) > 0 ? -std::sqrt(norm2) : std::sqrt(norm2);
    Scalar v[N] = {};
    v[k + 1] = h(k + 1, k) - alpha;
    for (int i = k + 2; i < N; ++i)
      v[i] = h(i, k);
    Scalar vv = 0;
    for (int i = k + 1; i < N; ++i)
      vv += v[i] * v[i];
    if (!(vv > Scalar(0))) continue;
    for (int j = 0; j < N; ++j) {  // H = (I - 2 v v^T / v^T v) H
      Scalar s = 0;
      for (int i = k + 1; i < N; ++i)
        s += v[i] * h(i, j);
      s *= Scalar(2) / vv;
      for (int i = k + 1; i < N; ++i)
        h(i, j) -= s * v[i];
    }
    for (int i = 0; i < N; ++i) {  // H = H (I - 2 v v^T / v^T v)
      Scalar s = 0;
      for (int j = k + 1; j < N; ++j)
        s += h(i, j) * v[j];
      s *= Scalar(2) / vv;
      for (int j = k + 1; j < N; ++j)
        h(i, j) -= s * v[j];
    }
    for (int i = k + 2; i < N; ++i)
      h(i, k) = 0;
  }

  // Shifted QR on the active block [lo, hi] of the complex Hessenberg matrix.
  Eigen::Matrix<C, N, N> t = h.template cast<C>();
  int hi = N - 1, iterations = 0;
  while (hi >= 0) {
    int lo = hi;
    while (lo > 0 && abs1(t(lo, lo - 1)) > eps * (abs1(t(lo - 1, lo - 1)) + abs1(t(lo, lo))))
      --lo;
    if (lo == hi) {  // deflated: t(hi, hi) is an eigenvalue
      out.values[hi] = t(hi, hi);
      if (hi > 0) t(hi, hi - 1) = C(0);
      --hi;
      iterations = 0;
      continue;
    }
    if (++iterations > 30) return Status::eigenvalues_not_converged;
    // Wilkinson shift: the eigenvalue of the trailing 2x2 nearer t(hi, hi);
    // every tenth step an exceptional shift breaks a cycle.
    C mu;
    if (iterations % 10 == 0) {
      mu = t(hi, hi) + C(Scalar(0.75) * abs1(t(hi, hi - 1)), 0);
    } else {
      const C a11 = t(hi - 1, hi - 1), a12 = t(hi - 1, hi), a21 = t(hi, hi - 1), a22 = t(hi, hi);
      const C half = (a11 - a22) / Scalar(2);
      const C root = std::sqrt(half * half + a12 * a21);
      const C r1 = a22 - a12 * a21 / (half + root), r2 = a22 - a12 * a21 / (half - root);
      const bool use1 = abs1(half + root) >= abs1(half - root);
      mu = use1 ? r1 : r2;
      if (!std::isfinite(mu.real()) || !std::isfinite(mu.imag())) mu = a22;
    }
    // QR of (T - mu I) by Givens rotations, then R Q + mu I.
    C cs[N], sn[N];
    Scalar cr[N];
    for (int k = lo; k <= hi; ++k)
      t(k, k) -= mu;
    for (int k = lo; k < hi; ++k) {
      const C x = t(k, k), y = t(k + 1, k);
      const Scalar r = std::sqrt(std::norm(x) + std::norm(y));
      if (r == Scalar(0)) {
        cr[k] = 1;
        cs[k] = C(1);
        sn[k] = C(0);
        continue;
      }
      // G = [c s; -conj(s) c] with c real: G [x; y] = [r'; 0].
      const Scalar c = std::abs(x) / r;
      const C phase = std::abs(x) > Scalar(0) ? x / std::abs(x) : C(1);
      const C s = phase * std::conj(y) / r;
      cr[k] = c;
      sn[k] = s;
      cs[k] = C(c);
      for (int j = k; j < N; ++j) {
        const C top = t(k, j), bottom = t(k + 1, j);
        t(k, j) = c * top + s * bottom;
        t(k + 1, j) = -std::conj(s) * top + c * bottom;
      }
    }
    for (int k = lo; k < hi; ++k) {  // times G^H on the right
      const Scalar c = cr[k];
      const C s = sn[k];
      for (int i = 0; i <= std::min(k + 2, hi); ++i) {
        const C left = t(i, k), right = t(i, k + 1);
        t(i, k) = c * left + std::conj(s) * right;
        t(i, k + 1) = -s * left + c * right;
      }
    }
    for (int k = lo; k <= hi; ++k)
      t(k, k) += mu;
  }

  // A real eigenvalue comes out of the complex iteration with an imaginary
  // part of rounding size (relative to |A|): made exactly real. The complex
  // ones come in conjugate pairs: each pair made exact, so that a caller can
  // list one member of each.
  const Scalar norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  for (int i = 0; i < N; ++i)
    if (std::abs(out.values[i].imag()) <= Scalar(64) * eps * norm) out.values[i].imag(0);
  for (int i = 0; i < N; ++i) {
    if (out.values[i].imag() <= Scalar(0)) continue;
    int best = -1;
    Scalar gap = 0;
    for (int j = 0; j < N; ++j) {
      if (out.values[j].imag() >= Scalar(0)) continue;
      const Scalar d = abs1(out.values[j] - std::conj(out.values[i]));
      if (best < 0 || d < gap) {
        best = j;
        gap = d;
      }
    }
    if (best >= 0) {
      const C mean = (out.values[i] + std::conj(out.values[best])) / Scalar(2);
      out.values[i] = mean;
      out.values[best] = std::conj(mean);
    }
  }

  const Eigen::Matrix<C, N, N> ac = a.template cast<C>();
  for (int k = 0; k < N; ++k) {
    Eigen::Matrix<C, N, 1> x;
    detail::null_vector<Scalar, N>(ac - out.values[k] * Eigen::Matrix<C, N, N>::Identity(), x);
    out.vectors.col(k) = x;
  }
  return Status::ok;
}

}  // namespace chutedyn

#endif  // CHUTEDYN_EIGEN_SMALL_HPP
