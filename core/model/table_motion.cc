#include "core/model/table_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slidelab {

namespace {

MotionSegment Rest(double t_begin, double t_end) {
  MotionSegment segment;
  segment.t_begin = t_begin;
  segment.t_end = t_end;
  return segment;
}

void AddTerm(MotionSegment* segment, double amplitude, double omega, double phase) {
  if (amplitude == 0.0) return;
  if (omega == 0.0) {  // a sinusoid of zero frequency is a constant
    segment->acc_begin += amplitude * std::sin(phase);
    return;
  }
  segment->terms[segment->term_count++] = Sinusoid{amplitude, omega, phase};
}

// a_g over a ramp of u_g = -(A/w^2) r(t) sin(w t) with r = (1 - cos(W t + psi)) / 2, W = pi / ramp:
// u_g = -(A/w^2) [sin(wt)/2 - sin((w+W)t + psi)/4 - sin((w-W)t - psi)/4], differentiated twice.
MotionSegment RampSegment(double t_begin, double t_end, double A, double w, double W, double psi) {
  MotionSegment segment = Rest(t_begin, t_end);
  const double scale = A / (w * w);
  AddTerm(&segment, scale * w * w / 2.0, w, 0.0);
  const double wp = w + W;
  const double wm = w - W;
  AddTerm(&segment, -scale * wp * wp / 4.0, wp, psi);
  // sin((w-W)t - psi) with w - W < 0 is -sin((W-w)t + psi).
  if (wm >= 0) AddTerm(&segment, -scale * wm * wm / 4.0, wm, -psi);
  else AddTerm(&segment, scale * wm * wm / 4.0, -wm, psi);
  return segment;
}

std::vector<MotionSegment> SineSegments(const SineExcitation& sine) {
  const double w = 2.0 * std::numbers::pi * sine.frequency;
  const double A = sine.amplitude;
  const double T = sine.duration;
  const double R = sine.ramp;
  std::vector<MotionSegment> segments;
  if (R > 0.0) {
    const double W = std::numbers::pi / R;
    segments.push_back(RampSegment(0.0, R, A, w, W, 0.0));
    if (T - R > R) {
      MotionSegment steady = Rest(R, T - R);
      AddTerm(&steady, A, w, 0.0);
      segments.push_back(steady);
    }
    // r = (1 - cos(pi (T - t) / R)) / 2 = (1 - cos(W t - W T)) / 2.
    segments.push_back(RampSegment(T - R, T, A, w, W, -W * T));
  } else {
    MotionSegment steady = Rest(0.0, T);
    AddTerm(&steady, A, w, 0.0);
    steady.vel_begin = -A / w;  // u_g = -(A/w^2) sin(wt): the table starts moving
    segments.push_back(steady);
  }
  return segments;
}

std::vector<MotionSegment> PulseSegments(const PulseExcitation& pulse, double duration) {
  std::vector<MotionSegment> segments;
  MotionSegment shape = Rest(0.0, pulse.length);
  if (pulse.shape == PulseShape::kRectangular) shape.acc_begin = pulse.amplitude;
  else AddTerm(&shape, pulse.amplitude, 2.0 * std::numbers::pi / pulse.length, 0.0);
  segments.push_back(shape);
  if (duration > pulse.length) segments.push_back(Rest(pulse.length, duration));
  return segments;
}

std::vector<MotionSegment> RecordSegments(const RecordExcitation& record) {
  std::vector<MotionSegment> segments;
  const auto& a = record.acceleration;
  const double dt = record.sample_dt;
  segments.reserve(a.size());
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    MotionSegment segment = Rest(static_cast<double>(i) * dt, static_cast<double>(i + 1) * dt);
    segment.acc_begin = a[i];
    segment.acc_slope = (a[i + 1] - a[i]) / dt;
    segments.push_back(segment);
  }
  return segments;
}

}  // namespace

double TableMotion::SegmentAcceleration(const MotionSegment& s, double t) {
  double a = s.acc_begin + s.acc_slope * (t - s.t_begin);
  for (int j = 0; j < s.term_count; ++j) a += s.terms[j].amplitude * std::sin(s.terms[j].omega * t + s.terms[j].phase);
  return a;
}

double TableMotion::SegmentJerk(const MotionSegment& s, double t) {
  double jerk = s.acc_slope;
  for (int j = 0; j < s.term_count; ++j) {
    const Sinusoid& term = s.terms[j];
    jerk += term.amplitude * term.omega * std::cos(term.omega * t + term.phase);
  }
  return jerk;
}

double TableMotion::SegmentVelocity(const MotionSegment& s, double t) {
  const double tau = t - s.t_begin;
  double v = s.vel_begin + s.acc_begin * tau + 0.5 * s.acc_slope * tau * tau + s.terms_vel_offset;
  for (int j = 0; j < s.term_count; ++j) {
    const Sinusoid& term = s.terms[j];
    v -= term.amplitude / term.omega * std::cos(term.omega * t + term.phase);
  }
  return v;
}

double TableMotion::SegmentDisplacement(const MotionSegment& s, double t) {
  const double tau = t - s.t_begin;
  double u = s.disp_begin + (s.vel_begin + s.terms_vel_offset) * tau + 0.5 * s.acc_begin * tau * tau +
             s.acc_slope * tau * tau * tau / 6.0 + s.terms_disp_offset;
  for (int j = 0; j < s.term_count; ++j) {
    const Sinusoid& term = s.terms[j];
    u -= term.amplitude / (term.omega * term.omega) * std::sin(term.omega * t + term.phase);
  }
  return u;
}

TableMotion::TableMotion(std::vector<MotionSegment> segments) : segments_(std::move(segments)) {
  for (auto& segment : segments_) {
    segment.terms_vel_offset = 0.0;
    segment.terms_disp_offset = 0.0;
    for (int j = 0; j < segment.term_count; ++j) {
      const Sinusoid& term = segment.terms[j];
      const double begin_phase = term.omega * segment.t_begin + term.phase;
      segment.terms_vel_offset += term.amplitude / term.omega * std::cos(begin_phase);
      segment.terms_disp_offset += term.amplitude / (term.omega * term.omega) * std::sin(begin_phase);
    }
  }
  for (std::size_t i = 1; i < segments_.size(); ++i) {
    const MotionSegment& previous = segments_[i - 1];
    segments_[i].vel_begin = SegmentVelocity(previous, previous.t_end);
    segments_[i].disp_begin = SegmentDisplacement(previous, previous.t_end);
  }
  if (!segments_.empty() && segments_.front().t_begin == 0.0) {
    const double dt = segments_.front().t_end;
    bool uniform = dt > 0.0;
    for (std::size_t i = 0; uniform && i < segments_.size(); ++i) {
      uniform = std::abs(segments_[i].t_begin - static_cast<double>(i) * dt) <= 1e-9 * dt &&
                std::abs(segments_[i].t_end - segments_[i].t_begin - dt) <= 1e-9 * dt;
    }
    uniform_dt_ = uniform ? dt : 0.0;
  }
}

TableMotion TableMotion::FromExcitation(const Excitation& excitation) {
  std::vector<MotionSegment> segments;
  switch (excitation.kind()) {
    case ExcitationKind::kSine: segments = SineSegments(std::get<SineExcitation>(excitation.motion)); break;
    case ExcitationKind::kPulse:
      segments = PulseSegments(std::get<PulseExcitation>(excitation.motion), excitation.duration);
      break;
    case ExcitationKind::kRecord: segments = RecordSegments(std::get<RecordExcitation>(excitation.motion)); break;
  }
  const double motion_end = segments.empty() ? 0.0 : segments.back().t_end;
  if (excitation.tail > 0.0 || segments.empty()) segments.push_back(Rest(motion_end, motion_end + excitation.tail));
  return TableMotion(std::move(segments));
}

int TableMotion::segment_index(double t, Side side) const {
  if (segments_.empty() || t < segments_.front().t_begin) return -1;
  int index = 0;
  if (uniform_dt_ > 0.0) {
    index = static_cast<int>(std::min(static_cast<std::size_t>(t / uniform_dt_), segments_.size() - 1));
    // t / dt can round either way of a boundary: settle it on the segments' own times.
    if (index + 1 < static_cast<int>(segments_.size()) && t >= segments_[index + 1].t_begin) ++index;
    if (index > 0 && t < segments_[index].t_begin) --index;
  } else {
    auto after = std::upper_bound(segments_.begin(), segments_.end(), t,
                                  [](double time, const MotionSegment& s) { return time < s.t_begin; });
    index = static_cast<int>(after - segments_.begin()) - 1;
  }
  if (side == Side::kLeft && index > 0 && t <= segments_[index].t_begin) --index;
  return index;
}

MotionSample TableMotion::Evaluate(double t, Side side) const {
  MotionSample out;
  EvaluateInto(t, side, &out.acceleration, &out.velocity, &out.displacement, &out.jerk);
  return out;
}

void TableMotion::EvaluateInto(double t, Side side, double* acc_out, double* vel_out, double* disp_out,
                               double* jerk_out) const {
  const int i = segment_index(t, side);
  if (i < 0 || t > end_time()) {
    *acc_out = 0.0;
    *vel_out = velocity(t);
    *disp_out = displacement(t);
    *jerk_out = 0.0;
    return;
  }
  // One sine and cosine per term serve all four quantities.
  const MotionSegment& s = segments_[i];
  const double tau = t - s.t_begin;
  double a = s.acc_begin + s.acc_slope * tau;
  double jerk = s.acc_slope;
  double v = s.vel_begin + s.acc_begin * tau + 0.5 * s.acc_slope * tau * tau + s.terms_vel_offset;
  double u = s.disp_begin + (s.vel_begin + s.terms_vel_offset) * tau + 0.5 * s.acc_begin * tau * tau +
             s.acc_slope * tau * tau * tau / 6.0 + s.terms_disp_offset;
  for (int j = 0; j < s.term_count; ++j) {
    const Sinusoid& term = s.terms[j];
    const double sin_now = std::sin(term.omega * t + term.phase), cos_now = std::cos(term.omega * t + term.phase);
    a += term.amplitude * sin_now;
    jerk += term.amplitude * term.omega * cos_now;
    v -= term.amplitude / term.omega * cos_now;
    u -= term.amplitude / (term.omega * term.omega) * sin_now;
  }
  *acc_out = a;
  *vel_out = v;
  *disp_out = u;
  *jerk_out = jerk;
}

double TableMotion::next_breakpoint(double t) const {
  const int index = segment_index(t);
  if (index < 0) return segments_.empty() ? INFINITY : segments_.front().t_begin;
  const double end = segments_[index].t_end;
  return end > t ? end : INFINITY;
}

// Past the end the table rests: zero acceleration, its last velocity.
double TableMotion::acceleration(double t, Side side) const {
  const int i = segment_index(t, side);
  if (i < 0 || t > end_time()) return 0.0;
  return SegmentAcceleration(segments_[i], t);
}

double TableMotion::jerk(double t, Side side) const {
  const int i = segment_index(t, side);
  if (i < 0 || t > end_time()) return 0.0;
  return SegmentJerk(segments_[i], t);
}

double TableMotion::velocity(double t) const {
  const int i = segment_index(t);
  if (i < 0) return segments_.empty() ? 0.0 : segments_.front().vel_begin;
  const MotionSegment& s = segments_[i];
  return SegmentVelocity(s, std::min(t, s.t_end));
}

double TableMotion::displacement(double t) const {
  const int i = segment_index(t);
  if (i < 0) return segments_.empty() ? 0.0 : segments_.front().disp_begin;
  const MotionSegment& s = segments_[i];
  if (t <= s.t_end) return SegmentDisplacement(s, t);
  return SegmentDisplacement(s, s.t_end) + SegmentVelocity(s, s.t_end) * (t - s.t_end);
}

}  // namespace slidelab
