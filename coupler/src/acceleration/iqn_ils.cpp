// IQN-ILS (Degroote, Bathe & Vierendeels 2009, Computers & Structures 87):
// with V = [dr_i] and W = [dx~_i], the differences of successive residuals and
// outputs (newest first, this step's and those of up to `reuse_steps` earlier
// steps), solve min |V alpha + r_k| and take x_{k+1} = x~_k + W alpha. The
// least squares are solved by a QR decomposition built column by column with
// modified Gram-Schmidt; a column whose remaining part is below
// filter_epsilon times its norm is dropped (QR1 filter, Haelterman et al. 2016).
// With no column yet, the step is a relaxation x + omega r.
//
// Safeguard: the secant model is only as good as the columns it is built from;
// columns of earlier steps, or differences dominated by the solvers' own
// tolerances, can give an update that makes the residual grow by orders of
// magnitude. When an iterate's residual exceeds kRestartGrowth times the
// step's first residual, all columns are discarded and the iteration restarts
// by relaxation from the best iterate of the step (Degroote et al. 2009 note the
// same loss of the quasi-Newton property after large changes of the interface).
#include "acceleration_methods.hpp"

namespace cosim {

IqnIls::IqnIls(double omega, int reuse_steps, double epsilon)
    : omega_(omega), reuse_steps_(reuse_steps), epsilon_(epsilon) {}

Eigen::VectorXd IqnIls::next(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde) {
  Eigen::VectorXd r = x_tilde - x;
  const double r_norm = r.norm();
  if (!have_previous_) first_residual_norm_ = r_norm;
  if (!have_previous_ || r_norm < best_residual_.norm()) best_input_ = x, best_residual_ = r;
  if (have_previous_ && r_norm > kRestartGrowth * first_residual_norm_) {
    ++restarts_;
    current_.clear();
    history_.clear();
    have_previous_ = false;
    return best_input_ + omega_ * best_residual_;
  }
  if (have_previous_) {
    current_.emplace_front(r - previous_residual_, x_tilde - previous_output_);
  }
  previous_residual_ = r;
  previous_output_ = x_tilde;
  have_previous_ = true;

  // Columns, newest first: this step's, then the kept steps'.
  std::vector<const Column*> columns;
  for (const auto& c : current_) columns.push_back(&c);
  for (const auto& step : history_)
    for (const auto& c : step) columns.push_back(&c);
  if (columns.empty()) return x + omega_ * r;

  const Eigen::Index n = r.size();
  Eigen::MatrixXd Q(n, 0), R(0, 0);
  std::vector<const Column*> kept;
  for (const Column* c : columns) {
    Eigen::VectorXd q = c->dr;
    const double norm = q.norm();
    if (norm == 0) continue;
    Eigen::VectorXd coefficients(Q.cols());
    for (Eigen::Index j = 0; j < Q.cols(); ++j) {
      coefficients(j) = Q.col(j).dot(q);
      q -= coefficients(j) * Q.col(j);
    }
    const double remaining = q.norm();
    if (remaining < epsilon_ * norm) continue;  // nearly dependent: filtered out
    Eigen::Index k = Q.cols();
    Q.conservativeResize(n, k + 1);
    Q.col(k) = q / remaining;
    R.conservativeResize(k + 1, k + 1);
    R.row(k).setZero();
    R.col(k).head(k) = coefficients;
    R(k, k) = remaining;
    kept.push_back(c);
  }
  if (kept.empty()) return x + omega_ * r;
  Eigen::VectorXd alpha = R.triangularView<Eigen::Upper>().solve(-(Q.transpose() * r));
  Eigen::VectorXd update = x_tilde;
  for (std::size_t j = 0; j < kept.size(); ++j) update += alpha(static_cast<Eigen::Index>(j)) * kept[j]->dx_tilde;
  return update;
}

void IqnIls::end_step() {
  if (reuse_steps_ > 0 && !current_.empty()) {
    history_.push_front(std::move(current_));
    while (static_cast<int>(history_.size()) > reuse_steps_) history_.pop_back();
  }
  current_.clear();
  have_previous_ = false;
}

void IqnIls::archive(StateArchive& a) {
  // Between steps this step's columns are empty and the best iterate is
  // unset: the kept steps' columns are the whole history.
  auto s = a.scope("iqn_ils");
  a.field("restarts", restarts_);
  long steps = static_cast<long>(history_.size());
  a.field("kept_steps", steps);
  if (!a.saving()) history_.assign(static_cast<std::size_t>(steps), {});
  for (long k = 0; k < steps; ++k) {
    auto step = a.scope(std::to_string(k));
    std::deque<Column>& columns = history_[static_cast<std::size_t>(k)];
    long n = static_cast<long>(columns.size());
    a.field("columns", n);
    for (long j = 0; j < n; ++j) {
      auto column = a.scope(std::to_string(j));
      std::vector<double> dr, dx;
      if (a.saving()) {
        const Column& c = columns[static_cast<std::size_t>(j)];
        dr.assign(c.dr.data(), c.dr.data() + c.dr.size());
        dx.assign(c.dx_tilde.data(), c.dx_tilde.data() + c.dx_tilde.size());
      }
      a.field("dr", dr);
      a.field("dx_tilde", dx);
      if (!a.saving())
        columns.emplace_back(Eigen::Map<Eigen::VectorXd>(dr.data(), static_cast<Eigen::Index>(dr.size())),
                             Eigen::Map<Eigen::VectorXd>(dx.data(), static_cast<Eigen::Index>(dx.size())));
    }
  }
}

}  // namespace cosim
