#pragma once
// The Basset history force on a sphere (Basset 1888; Maxey & Riley 1983):
//
//   F_B(t) = (3/2) D^2 sqrt(pi rho mu) integral_{t0}^{t} (du_r/dtau) / sqrt(t - tau) dtau,
//   u_r = u_f - u_p  (N; the sign follows u_r, as drag does).
//
// History. The relative velocity is stored at the accepted step points
// (non-uniform times) and taken as piecewise linear between them. A segment
// from (t_a, u_a) to (t_b, u_b) contributes exactly
//   s * 2 (sqrt(t - t_a) - sqrt(t - t_b)) = 2 (u_b - u_a) / (sqrt(t - t_a) + sqrt(t - t_b)),
// (the second form has no cancellation), and the open segment from the last
// stored point to the (t, u_r) of the current evaluation is added on the
// fly, so the force is right at any RK stage or trial step.
//
// Impacts (Lukerchenko, Dolansky & Vlasak 2012: the collision part is of the
// same size as the flight part and largely cancels it). A velocity jump
// Delta at t_j is stored as two points at the same time. The pure jump gives
// Delta / sqrt(t - t_j), infinite at t = t_j, where an integrator evaluates
// the rate right after the impact. A real impact lasts a finite contact time
// delta (Hertzian contact of a sand grain: about a microsecond), so the jump
// is taken as a linear ramp over [t_j - delta, t_j]:
//   Delta * 2 / (sqrt(t - t_j + delta) + sqrt(t - t_j)),
// which is 2 Delta / sqrt(delta) at t_j and Delta / sqrt(t - t_j) to a
// relative error below delta / (4 (t - t_j)) afterwards (2.5e-5 at 10 us
// with the default delta = 1 us).
//
// Memory and cost (van Hinsberg, ten Thije Boonkkamp & Clercx 2011,
// J. Comput. Phys. 230, 1465: a window plus an exponential tail). Points
// younger than the window T_w are kept and integrated exactly. A segment
// whose newest point is older than T_w at a commit is folded into a sum of
// exponentials: for s >= T_w the kernel is
//   1/sqrt(s) = (1/sqrt(pi)) integral exp(y/2 - s e^y) dy   (Laplace form)
// ~= sum_k w_k exp(-lambda_k s),  lambda_k = e^{y_k}/T_w,
//    w_k = h e^{y_k/2} / sqrt(pi T_w),  y_k = kTailTopNode - (K - 1 - k) h,
// the trapezoidal rule in y (geometrically convergent for this analytic
// integrand; this derivation replaces van Hinsberg's fitted coefficients),
// with the slowest mode also carrying the rule's left remainder
// integral_{-inf}^{y_0} e^{y/2} dy = 2 e^{y_0/2}. With K = kTailModes = 40
// and h = kTailStep = 0.75 (nodes from y = -25.65 to 3.6) the relative error
// of the kernel is below 1e-5 for T_w <= s <= 1e4 T_w and below 5e-5 up to
// 1e6 T_w (measured in the tests; h = 0.7 gives 1e-5 and 1e-4);
// beyond that the tail decays faster than 1/sqrt(s), so history older than
// ~1e6 T_w fades out (its contribution is below (variation of u_r) /
// sqrt(1e6 T_w)).
// Each mode of a folded linear segment is integrated exactly.
//
// Cost. The modes are referenced at the last committed time t_c, so a
// force() at t = t_c + tau needs exp(-lambda_k tau) for each mode. For the
// slow modes, where x = lambda_k tau <= kSeriesLimit, that factor is its
// Taylor polynomial of degree kSeriesDegree, whose truncation error
// x^4/4! <= 4.2e-18 is below half an ulp of 1 (1.1e-16): equal to exp to
// rounding. Summed over the slow modes, the polynomial is one running sum
// per power of tau, set at each commit, so that a force() costs one sqrt
// per window point plus an exponential for each fast mode only (about 12
// of 40 at the default scene's steps; none at tau = 0). Folding and
// re-referencing use the same series, and -expm1(-x)/x its own
// (sum of (-x)^n/(n+1)!, error x^4/5!). A degree of 7 up to x = 0.025
// (error x^8/8! <= 3.8e-18) halves the fast modes but doubles the sums:
// BM_BassetHop measured the two the same.

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace saltbed {

// Modes and step of the exponential tail (see above).
inline constexpr int kTailModes = 40;
inline constexpr double kTailStep = 0.75;
inline constexpr double kTailTopNode = 3.6;  // y of the fastest mode: e^{-e^3.6} ~ 1e-16
// x = lambda tau up to which exp(-x) is taken as its Taylor polynomial of
// degree kSeriesDegree (error x^4/4! <= 4.2e-18, below rounding; above).
inline constexpr int kSeriesDegree = 3;
inline constexpr double kSeriesLimit = 1.0e-4;

// exp(-x) for x >= 0 as the history evaluates it: up to kSeriesLimit its
// Taylor polynomial of degree kSeriesDegree, above it std::exp.
double basset_decay(double x);
// -expm1(-x)/x for x >= 0 (1 at 0), the mean of exp(-lambda s) over a
// segment of x = lambda L, by the same rule.
double basset_segment_mean(double x);

// The window T_w is a choice of cost, not of physics: the tail is accurate
// (kernel error below 1e-5) for every s >= T_w. The flight model takes the
// Stokes response time, which grows as D^2 (0.044 s for 0.5 mm sand,
// 1.6 s for 3 mm gravel), so that a coarse grain kept thousands of points
// a force() at small fixed steps (a 1.8 mm grain at 2e-5 s steps: 27 000).
// It is bounded by both:
// kMaxBassetWindow (s): just above the Stokes time of the default sand, so
// that its runs keep their window;
inline constexpr double kMaxBassetWindow = 0.05;
// kBassetWindowSteps: with a fixed step h, at most this many steps of
// history in the window (T_w <= 256 h).
inline constexpr double kBassetWindowSteps = 256.0;

struct BassetOptions {
  // T_w (s), > 0: history younger than this is kept exactly. The flight
  // model uses its Stokes drag response time (see FlightModel).
  double window = 1.0e-2;
  // delta (s), > 0: contact time over which an impact's jump is spread.
  double impact_duration = 1.0e-6;
};

class BassetHistory {
 public:
  // D (m) > 0, rho (kg/m^3) > 0, nu (m^2/s) > 0. Throws InputError.
  BassetHistory(double diameter, double fluid_density, double kinematic_viscosity,
                BassetOptions options = {});

  // Start a new history at t with u_r (m/s): no force until u_r changes.
  void reset(double t, const Eigen::Vector2d& relative_velocity);
  // Append the state of an accepted step at t >= the last stored time.
  void commit(double t, const Eigen::Vector2d& relative_velocity);
  // An impact at t: u_r jumps to relative_velocity_after.
  void jump(double t, const Eigen::Vector2d& relative_velocity_after);

  // F_B (N) at t >= the last stored time, with the current u_r.
  Eigen::Vector2d force(double t, const Eigen::Vector2d& relative_velocity_now) const;
  // The history integral alone (m/s^(1/2)), F_B = prefactor() * integral.
  Eigen::Vector2d integral(double t, const Eigen::Vector2d& relative_velocity_now) const;
  double prefactor() const { return prefactor_; }  // (3/2) D^2 sqrt(pi rho mu), kg/s^(1/2)

  std::size_t window_points() const { return points_.size() - first_; }
  const BassetOptions& options() const { return options_; }
  // The tail kernel sum_k w_k exp(-lambda_k s) at s (s^-1/2), for tests.
  double tail_kernel(double s) const;
  // Exact equality of the stored history (bitwise on doubles).
  bool same_state(const BassetHistory& other) const;

 private:
  struct Point {
    double t;
    Eigen::Vector2d u;
  };
  void fold_old(double t_now);
  void push(double t, const Eigen::Vector2d& u);
  // Moves the modes' reference time to t (>= t_ref_) and sets the slow
  // modes' running sums for force() after it.
  void rereference(double t);
  void set_series_sums();

  BassetOptions options_;
  double prefactor_ = 0.0;
  std::vector<Point> points_;  // [first_, end) is the window
  std::size_t first_ = 0;
  // Tail: modes referenced at t_ref_; M_k = integral of u_r' exp(-lambda_k (t_ref - tau)).
  double t_ref_ = 0.0;
  double lambda_[kTailModes];
  double weight_[kTailModes];
  Eigen::Vector2d mode_[kTailModes];
  bool tail_empty_ = true;
  // series_[n][j] = sum over k < j of w_k M_k lambda_k^n / n!: the Taylor
  // polynomial of the first j modes' exp(-lambda_k tau), one sum per power.
  Eigen::Vector2d series_[kSeriesDegree + 1][kTailModes + 1];
};

}  // namespace saltbed
