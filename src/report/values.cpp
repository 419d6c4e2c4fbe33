#include "report/values.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace crossdyn::report {
namespace {

bool digit(char c) { return c >= '0' && c <= '9'; }

// The decimal number starting at s[i] ([-+]digits[.digits][e[-+]digits],
// or .digits), its length; 0 if none. `has_point` says whether it has a
// fraction or an exponent.
std::size_t number_at(const std::string& s, std::size_t i, bool& has_point) {
  std::size_t k = i;
  has_point = false;
  if (k < s.size() && (s[k] == '-' || s[k] == '+')) ++k;
  const std::size_t start = k;
  while (k < s.size() && digit(s[k])) ++k;
  if (k < s.size() && s[k] == '.') {
    ++k, has_point = true;
    while (k < s.size() && digit(s[k])) ++k;
  }
  if (k == start || (k == start + 1 && s[start] == '.')) return 0;
  if (k < s.size() && (s[k] == 'e' || s[k] == 'E')) {
    std::size_t e = k + 1;
    if (e < s.size() && (s[e] == '-' || s[e] == '+')) ++e;
    if (e < s.size() && digit(s[e])) {
      while (e < s.size() && digit(s[e])) ++e;
      k = e, has_point = true;
    }
  }
  return k - i;
}

// A number may start here: not inside a word ("arm3", "x2") or after a dot.
bool boundary_before(const std::string& s, std::size_t i) {
  if (i == 0) return true;
  const char p = s[i - 1];
  return !(std::isalnum(static_cast<unsigned char>(p)) || p == '_' || p == '.');
}
bool boundary_after(const std::string& s, std::size_t end) {
  if (end >= s.size()) return true;
  const char n = s[end];
  return !(std::isalnum(static_cast<unsigned char>(n)) || n == '_' || n == '.');
}

double parse(const std::string& token) { return std::strtod(token.c_str(), nullptr); }

}  // namespace

std::string shortest_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string tidy_numbers(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool has_point = false;
    const std::size_t n = boundary_before(text, i) ? number_at(text, i, has_point) : 0;
    if (n > 0 && has_point && boundary_after(text, i + n)) {
      const std::string token = text.substr(i, n);
      const std::string s = shortest_number(parse(token));
      out += s.size() < token.size() ? s : token;
      i += n;
    } else if (n > 0) {
      out += text.substr(i, n);
      i += n;
    } else {
      out += text[i++];
    }
  }
  return out;
}

std::optional<NumberList> number_list(const std::string& text) {
  NumberList out;
  std::size_t i = 0;
  auto separator = [](char c) {
    return c == ' ' || c == ',' || c == '(' || c == ')' || c == '[' || c == ']';
  };
  while (i < text.size()) {
    if (separator(text[i])) {
      ++i;
      continue;
    }
    bool has_point = false;
    const std::size_t n = number_at(text, i, has_point);
    if (n > 0 && boundary_after(text, i + n)) {
      out.values.push_back(parse(text.substr(i, n)));
      i += n;
      continue;
    }
    // "inf", "-inf", "nan" as numbers.
    for (const char* word : {"-inf", "inf", "nan"}) {
      const std::string w = word;
      if (text.compare(i, w.size(), w) == 0 && boundary_after(text, i + w.size())) {
        out.values.push_back(w == "nan" ? NAN : (w[0] == '-' ? -INFINITY : INFINITY));
        i += w.size();
        goto next;
      }
    }
    // One trailing unit word (no spaces after it) ends the list.
    if (!out.values.empty() && text.find(' ', i) == std::string::npos) {
      out.unit = text.substr(i);
      return out;
    }
    return std::nullopt;
  next:;
  }
  if (out.values.empty()) return std::nullopt;
  return out;
}

bool overridden_by_value(const std::string& used, const std::string& engine_default, bool declared) {
  if (used == engine_default) return false;
  const auto a = number_list(used), b = number_list(engine_default);
  if (!a || !b) return declared;
  if (a->unit != b->unit) return declared;
  const std::size_t n = std::max(a->values.size(), b->values.size());
  if (a->values.size() != n && a->values.size() != 1) return true;
  if (b->values.size() != n && b->values.size() != 1) return true;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = a->values[a->values.size() == 1 ? 0 : k], y = b->values[b->values.size() == 1 ? 0 : k];
    if (!(x == y || (std::isnan(x) && std::isnan(y)))) return true;
  }
  return false;
}

}  // namespace crossdyn::report
