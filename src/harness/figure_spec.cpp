#include "harness/figure_spec.hpp"

#include "results/junit.hpp"

namespace crossdyn::harness {

Json curves_figure(const std::string& name, const std::string& title, const std::string& x,
                   const std::string& y, const std::string& xlabel, const std::string& ylabel,
                   const std::string& caption) {
  return {{"name", name}, {"title", title},   {"kind", "curves"}, {"x", x},
          {"y", y},       {"xlabel", xlabel}, {"ylabel", ylabel}, {"logx", false},
          {"logy", true}, {"abs_y", false},   {"points", false},  {"caption", caption}};
}

Json bars_figure(const std::string& name, const std::string& title,
                 const std::vector<std::pair<std::string, std::string>>& categories,
                 const std::string& xlabel, const std::string& ylabel, const std::string& caption) {
  Json bars = Json::array();
  for (const auto& [label, metric] : categories) bars.push_back({{"label", label}, {"metric", metric}});
  return {{"name", name},     {"title", title},   {"kind", "bars"}, {"bars", bars},
          {"xlabel", xlabel}, {"ylabel", ylabel}, {"logy", true},   {"caption", caption}};
}

std::string caption_number(double v) { return results::short_number(Json(v)); }

std::string caption_numbers(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + caption_number(v[i]);
  return s + "]";
}

}  // namespace crossdyn::harness
