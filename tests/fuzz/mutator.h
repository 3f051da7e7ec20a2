#pragma once
// Seeded mutations of a YAML file's text for the fuzz tests: each call applies one to five edits
// that a person or a broken tool could make (a line lost, doubled or moved, a number replaced by
// an extreme, a scalar by a list or a map, a key misspelt, the text cut short, stray bytes), so
// that most mutants stay YAML and reach the loaders' field checks, and some do not.

#include <array>
#include <cctype>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace wpg::fuzz {

/// The whole text of a file (an original to mutate, or what a run printed).
inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class YamlMutator {
 public:
  explicit YamlMutator(std::uint32_t seed) : random_(seed) {}

  std::string mutate(const std::string& text) {
    std::string s = text;
    const int edits = 1 + pick(5);
    for (int e = 0; e < edits; ++e) s = edit(s);
    return s;
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }

  static std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= s.size(); ++i) {
      if (i == s.size() || s[i] == '\n') {
        out.push_back(s.substr(start, i - start));
        start = i + 1;
      }
    }
    return out;
  }
  static std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += v[i] + (i + 1 < v.size() ? "\n" : "");
    return s;
  }

  /// The [begin, end) of every number in the text.
  static std::vector<std::pair<std::size_t, std::size_t>> numbers(const std::string& s) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for (std::size_t i = 0; i < s.size();) {
      const bool startsNumber = (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '-' || s[i] == '.') &&
                                (i == 0 || !std::isalnum(static_cast<unsigned char>(s[i - 1]))) && s[i] != '_';
      if (!startsNumber) {
        ++i;
        continue;
      }
      std::size_t j = i + 1;
      while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.' || s[j] == 'e' ||
                              s[j] == 'E' || s[j] == '-' || s[j] == '+'))
        ++j;
      if (std::isdigit(static_cast<unsigned char>(s[j - 1]))) out.emplace_back(i, j);
      i = j;
    }
    return out;
  }

  std::string edit(const std::string& s) {
    static const std::array<const char*, 22> kValues = {
        "0",   "-0.0", "-1",   "1e308", "-1e308", "1e-320", ".nan", ".inf",   "-.inf",  "nan",  "99999999999999999999",
        "2.5", "1000", "\"\"", "~",     "x",      "[]",     "{}",   "[1, 2]", "{a: 1}", "true", "0x10"};
    static const std::array<const char*, 10> kJunk = {"\t", ":",  "- ",       "{",        "]",
                                                      "&a", "*a", "!!binary", "\xff\xfe", "#"};
    std::vector<std::string> v = lines(s);
    const int n = static_cast<int>(v.size());
    switch (pick(10)) {
      case 0:  // a line lost
        if (n > 1) v.erase(v.begin() + pick(n));
        return joined(v);
      case 1: {  // a line doubled
        const int i = pick(n);
        v.insert(v.begin() + i, v[i]);
        return joined(v);
      }
      case 2:  // two lines swapped
        if (n > 1) std::swap(v[pick(n)], v[pick(n)]);
        return joined(v);
      case 3:
      case 4:
      case 5: {  // a number replaced
        const auto found = numbers(s);
        if (found.empty()) return s + "\n" + kValues[pick(kValues.size())];
        const auto [b, e] = found[pick(static_cast<int>(found.size()))];
        return s.substr(0, b) + kValues[pick(kValues.size())] + s.substr(e);
      }
      case 6: {  // a key misspelt or emptied
        const int i = pick(n);
        const auto colon = v[i].find(':');
        if (colon == std::string::npos || colon == 0) return joined(v);
        v[i].insert(colon, pick(2) ? "x" : "");
        if (pick(3) == 0) v[i] = v[i].substr(0, colon + 1);
        return joined(v);
      }
      case 7:  // cut short
        return s.substr(0, pick(static_cast<int>(s.size()) + 1));
      case 8: {  // stray bytes
        std::string t = s;
        t.insert(pick(static_cast<int>(t.size()) + 1), kJunk[pick(kJunk.size())]);
        return t;
      }
      default: {  // the indentation of a line changed
        const int i = pick(n);
        v[i] = pick(2) ? "  " + v[i] : (v[i].rfind("  ", 0) == 0 ? v[i].substr(2) : v[i]);
        return joined(v);
      }
    }
  }

  std::mt19937 random_;
};

}  // namespace wpg::fuzz
