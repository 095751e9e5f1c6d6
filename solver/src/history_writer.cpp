#include "history_writer.hpp"

#include <algorithm>

namespace plinth::detail {

std::vector<std::string> history_names(const SimulationOptions& options) {
  std::vector<std::string> names{"t"};
  for (const HistoryRequest& r : options.histories) {
    if (r.channel == Channel::PointAcceleration) {
      names.push_back(options.points[static_cast<std::size_t>(r.point)].name + "_acceleration");
    } else {
      names.push_back(to_string(r.channel));
    }
  }
  return names;
}

void HistoryCollector::columns(const std::vector<std::string>& names) {
  history_.names = names;
  history_.columns.assign(names.size(), {});
  for (auto& c : history_.columns) c.reserve(rows_);
}

void HistoryCollector::row(std::span<const double> values) {
  for (std::size_t i = 0; i < values.size(); ++i) history_.columns[i].push_back(values[i]);
}

HistoryWriter::HistoryWriter(const SimulationOptions& options, const GroundMotion& motion, double t_final,
                             HistorySink* sink)
    : options_(options), motion_(motion), sink_(options.histories.empty() ? nullptr : sink) {
  t0_ = motion.start_time();
  next_ = t0_;
  dt_ = options.history_dt_s > 0 ? options.history_dt_s : motion.time_s[1] - motion.time_s[0];
  if (!sink_) return;
  expected_rows_ = static_cast<std::size_t>(std::min(1e7, (t_final - t0_) / dt_ + 2));
  values_.assign(options.histories.size() + 1, 0.0);
}

void HistoryWriter::write(const Model& model, const State& s, Mode mode, const Kinematics& k, const Forcing& f) {
  const double t = next_;
  values_[0] = t;
  for (std::size_t i = 0; i < options_.histories.size(); ++i) {
    const HistoryRequest& r = options_.histories[i];
    double v = 0.0;
    switch (r.channel) {
      case Channel::Theta: v = s.theta; break;
      case Channel::ThetaDot: v = s.theta_dot; break;
      case Channel::X: v = s.x; break;
      case Channel::XDot: v = s.x_dot; break;
      case Channel::Y: v = s.y; break;
      case Channel::YDot: v = s.y_dot; break;
      case Channel::Mode: v = static_cast<double>(mode); break;
      case Channel::NormalForce: v = k.normal_force; break;
      case Channel::FrictionForce: v = k.friction_force; break;
      case Channel::CgAcceleration: v = k.G_acc.x + f.a_h; break;
      case Channel::GroundAcceleration:
        // At the record's last sample the forcing already belongs to the zero motion after
        // it; the row shows the sample itself, so that integrating the history gives the
        // record's final velocity.
        v = t == motion_.end_time() ? motion_.accel_h_mps2.back() : f.a_h;
        break;
      case Channel::PointAcceleration: {
        const BodyPoint& p = options_.points[static_cast<std::size_t>(r.point)];
        const Vec2 rp{p.x_m, p.y_m - model.h};
        v = k.G_acc.x + k.theta_ddot * rotate_derivative(k.theta, rp).x -
            k.theta_dot * k.theta_dot * rotate(k.theta, rp).x + f.a_h;
        break;
      }
    }
    values_[i + 1] = v;
  }
  sink_->row(values_);
  ++index_;
  next_ = t0_ + static_cast<double>(index_) * dt_;
}

}  // namespace plinth::detail
