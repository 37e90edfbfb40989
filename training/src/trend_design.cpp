#include "trend_design.hpp"

#include <algorithm>
#include <cmath>

#include "suffusion/training/replicate_mean.hpp"
#include "suffusion/training/report_trends.hpp"

namespace suffusion::training::trend_design {

namespace {

// Run by run, b - a, or f(a, b) in general.
BySeed combined(const BySeed& a, const BySeed& b, const std::function<double(double, double)>& f) {
  BySeed c = a;
  for (std::size_t s = 0; s < a.size(); ++s) {
    for (std::size_t k = 0; k < a[s].size(); ++k) c[s][k] = f(a[s][k], b[s][k]);
  }
  return c;
}

// b - a of two independent sets.
Difference unpaired(const BySeed& a, const BySeed& b) {
  const ReplicateMean ma = replicate_mean(a), mb = replicate_mean(b);
  return {mb.mean - ma.mean, std::hypot(ma.standard_error, mb.standard_error),
          std::hypot(ma.start_scatter, mb.start_scatter)};
}

// b - a run by run (the same sample, and start, under two loads).
Difference paired(const BySeed& a, const BySeed& b) {
  const ReplicateMean m = replicate_mean(combined(a, b, [](double x, double y) { return y - x; }));
  return {m.mean, m.standard_error, m.start_scatter};
}

Difference paired_second_minus_first(const std::vector<BySeed>& v) { return paired(v[0], v[1]); }

}  // namespace

const std::vector<Scene>& scenes() {
  static const std::vector<Scene> list{
      {"hk-table6-2-01", "i = 2, p = 50 kPa, eta = 0"},  {"hk-table6-2-03", "i = 4, p = 50 kPa, eta = 0"},
      {"hk-table6-2-05", "i = 12, p = 50 kPa, eta = 0"}, {"hk-table6-2-07", "i = 4, p = 150 kPa, eta = 0"},
      {"hk-table6-2-11", "i = 4, p = 50 kPa, eta = 0.75"}, {"t1-d0-cp50", "staged i, 50 kPa, eta = 0"},
      {"t2-d1-cp50-1", "staged i, 50 kPa, eta = 0.43"},  {"t4-d3-cp50-1", "staged i, 50 kPa, eta = -0.27"},
      {"t11-d0-cp150", "staged i, 150 kPa, eta = 0"},
      {"size-ratio-6/t1-d0-cp50", "staged i, 50 kPa, eta = 0, size ratio 6"},
      {"size-ratio-6/t2-d1-cp50-1", "staged i, 50 kPa, eta = 0.43, size ratio 6"},
      {"size-ratio-6/t4-d3-cp50-1", "staged i, 50 kPa, eta = -0.27, size ratio 6"},
  };
  return list;
}

BySeed per_seed(const Outcomes& o, const std::string& scene, double RveOutcome::*measure) {
  BySeed v;
  for (const std::vector<RveOutcome>& starts : o.at(scene)) {
    v.emplace_back();
    for (const RveOutcome& r : starts) v.back().push_back(r.*measure);
  }
  return v;
}

std::vector<double> every_run(const BySeed& v) {
  std::vector<double> all;
  for (const std::vector<double>& starts : v) all.insert(all.end(), starts.begin(), starts.end());
  return all;
}

Difference Trend::of(const Outcomes& o) const {
  std::vector<BySeed> values;
  for (const std::string& scene : scenes) values.push_back(per_seed(o, scene, quantity));
  for (const BySeed& v : values) {
    for (const double x : every_run(v)) {
      if (!std::isfinite(x)) return {NAN, NAN, NAN};
    }
  }
  return difference(values);
}

const std::vector<Trend>& trends() {
  constexpr auto loss = &RveOutcome::mass_loss;
  static const std::vector<Trend> list{
      {"gradient", "mass loss rises with the gradient (i = 2 -> 12)", "m_e(i=12) - m_e(i=2), paired",
       {"hk-table6-2-01", "hk-table6-2-05"}, loss, paired_second_minus_first},
      {"levels-off", "and levels off (rise per unit i, 2 -> 4 above 4 -> 12)",
       "(m_e(4) - m_e(2)) / 2 - (m_e(12) - m_e(4)) / 8, paired", {"hk-table6-2-01", "hk-table6-2-03", "hk-table6-2-05"},
       loss,
       [](const std::vector<BySeed>& v) {
         // per unit gradient
         const BySeed rise_2_to_4 = combined(v[0], v[1], [](double i2, double i4) { return (i4 - i2) / 2.0; });
         const BySeed rise_4_to_12 = combined(v[1], v[2], [](double i4, double i12) { return (i12 - i4) / 8.0; });
         return paired(rise_4_to_12, rise_2_to_4);
       }},
      {"mean-stress", "mass loss falls as the mean stress rises (p = 50 -> 150 kPa)", "m_e(50 kPa) - m_e(150 kPa), paired",
       {"hk-table6-2-07", "hk-table6-2-03"}, loss, paired_second_minus_first},
      {"eta", "anisotropic stress erodes more (eta = 0 -> 0.75)", "m_e(0.75) - m_e(0), paired",
       {"hk-table6-2-03", "hk-table6-2-11"}, loss, paired_second_minus_first},
      {"t2", "anisotropic stress erodes more (Table 3.1 T1 -> T2, eta = 0 -> 0.43; thesis 4.1 % -> 6.9 %)",
       "m_e(T2) - m_e(T1), paired", {"t1-d0-cp50", "t2-d1-cp50-1"}, loss, paired_second_minus_first},
      {"t4", "anisotropic stress erodes more (Table 3.1 T1 -> T4, eta = 0 -> -0.27; thesis 4.1 % -> 8.1 %)",
       "m_e(T4) - m_e(T1), paired", {"t1-d0-cp50", "t4-d3-cp50-1"}, loss, paired_second_minus_first},
      {"t2-r6", "anisotropic stress erodes more (T1 -> T2 at the thesis' size ratio 6, fines 0.30-0.33 mm)",
       "m_e(T2) - m_e(T1), paired", {"size-ratio-6/t1-d0-cp50", "size-ratio-6/t2-d1-cp50-1"}, loss, paired_second_minus_first},
      {"t4-r6", "anisotropic stress erodes more (T1 -> T4 at the thesis' size ratio 6, fines 0.30-0.33 mm)",
       "m_e(T4) - m_e(T1), paired", {"size-ratio-6/t1-d0-cp50", "size-ratio-6/t4-d3-cp50-1"}, loss, paired_second_minus_first},
      {"critical-gradient", "the critical gradient rises with the confining stress (T1 -> T11; thesis 0.45 -> 0.70)",
       "i_c(T11) - i_c(T1)", {"t1-d0-cp50", "t11-d0-cp150"}, &RveOutcome::critical,
       [](const std::vector<BySeed>& v) { return unpaired(v[0], v[1]); }},
  };
  return list;
}

// On one seed the starts alone would give an error: no verdict, the samples' scatter is unknown.
const char* verdict(const Difference& d, int seeds) {
  if (seeds == 1) return "one seed: no verdict";
  if (std::isnan(d.value)) return "a run without a value: no verdict";
  if (d.value > d.standard_error) return "holds";
  if (d.value < -d.standard_error) return "contradicted";
  return "unresolved";
}

// The trends named by `keys` (all when empty), in the list's order.
std::vector<const Trend*> selected_trends(const std::vector<std::string>& keys) {
  std::vector<const Trend*> chosen;
  for (const Trend& t : trends()) {
    if (keys.empty() || std::find(keys.begin(), keys.end(), t.key) != keys.end()) chosen.push_back(&t);
  }
  return chosen;
}

bool needed(const std::vector<const Trend*>& chosen, const std::string& scene) {
  return std::any_of(chosen.begin(), chosen.end(), [&](const Trend* t) {
    return std::find(t->scenes.begin(), t->scenes.end(), scene) != t->scenes.end();
  });
}

}  // namespace suffusion::training::trend_design

namespace suffusion::training {

std::vector<std::string> trend_keys() {
  std::vector<std::string> keys;
  for (const trend_design::Trend& t : trend_design::trends()) keys.push_back(t.key);
  return keys;
}

}  // namespace suffusion::training
