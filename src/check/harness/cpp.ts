// The C++17 harness (standard library only): `g++ -O2 -std=c++17 NAME.cpp -o NAME` builds a program
// that speaks the line protocol of ./protocol.ts, with the student's function between the markers.
// It reads a case line with strtod (exact for the shortest round-trip decimals the encoder writes),
// prints with precision 17 (std::setprecision(17)), and writes each answer with one flush.
import type { CheckSpec, FunctionName } from '../types.ts';
import { BEGINS, ENDS, headLines, starterComment, type HarnessGenerator } from './common.ts';
import type { FunctionProtocol, ParamKind } from './protocol.ts';
import { OUTPUT_LIMIT } from '../sandbox-program.ts';

/** The C++ type of each parameter kind. */
const TYPE: Record<ParamKind, string> = {
  int: 'int',
  double: 'double',
  vec2: 'const std::array<double, 2>&',
  vec3: 'const Vec3&',
  mat3: 'const std::array<std::array<double, 3>, 3>&',
  points2: 'const std::vector<std::array<double, 2>>&',
  ipoints2: 'const std::vector<std::array<int, 2>>&',
  points3: 'const std::vector<Vec3>&',
  faces: 'const std::vector<std::array<int, 3>>&',
};

/** How the harness reads each parameter kind from the case's Reader `in`. */
const READ: Record<ParamKind, string> = {
  int: 'in.integer()',
  double: 'in.number()',
  vec2: 'in.array<double, 2>()',
  vec3: 'in.array<double, 3>()',
  mat3: 'in.matrix3()',
  points2: 'in.list<double, 2>()',
  ipoints2: 'in.list<int, 2>()',
  points3: 'in.list<double, 3>()',
  faces: 'in.list<int, 3>()',
};

/** Each function's return type and its starter's body (does nothing useful yet, but compiles). */
const PARTS: Record<FunctionName, { returns: string; stub: string }> = {
  solve: { returns: 'std::optional<std::array<double, 3>>', stub: 'return std::array<double, 3>{0, 0, 0};' },
  barycentric: { returns: 'std::array<double, 3>', stub: 'return {0, 0, 0};' },
  line: { returns: 'void', stub: 'setPixel(x1, y1);' },
  edges: { returns: 'std::vector<std::array<double, 3>>', stub: 'return {};' },
  insidePolygon: { returns: 'bool', stub: 'return false;' },
  fillPolygon: { returns: 'void', stub: '' },
  planes: { returns: 'std::vector<std::array<double, 4>>', stub: 'return {};' },
  insideBody: { returns: 'bool', stub: 'return false;' },
  viewMatrix: {
    returns: 'std::array<std::array<double, 4>, 4>',
    stub: 'return {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};',
  },
  project: { returns: 'std::optional<std::array<double, 2>>', stub: 'return std::array<double, 2>{0, 0};' },
  bezier: { returns: 'Vec3', stub: 'return points[0];' },
  backFacing: { returns: 'bool', stub: 'return false;' },
  intensity: { returns: 'double', stub: 'return 0;' },
  escape: { returns: 'int', stub: 'return 0;' },
};

/** The function's signature as the student writes it (documented in docs/your-code.md). */
function cppSignature(name: FunctionName, proto: FunctionProtocol): string {
  return `${PARTS[name].returns} ${name}(${proto.params.map((q) => `${TYPE[q.kind]} ${q.name}`).join(', ')})`;
}

/** The starter's comment in C++'s words. */
const cppish = (line: string) => line.replace(/\bnull\b/g, 'std::nullopt').replace(/points\.length/g, 'points.size()');

function generate(spec: CheckSpec, proto: FunctionProtocol): string {
  const name = spec.name;
  const pixels = proto.answer === 'pixels';
  const stub = PARTS[name].stub;
  const comment = starterComment(spec).map((l) => `// ${cppish(l)}`.trimEnd());
  const reads = proto.params.map((q, i) => `  const auto a${i} = ${READ[q.kind]};`).join('\n');
  const call = `${name}(${proto.params.map((_, i) => `a${i}`).join(', ')})`;
  return `${headLines(cpp, name)
    .map((l) => `// ${l}`)
    .join('\n')}
//
// icg check ${name} --exec "${cpp.run(name)}" holds ${name} against ours (see "icg harness --help").
// Write ${name} between the two marker lines; everything else is the harness. What you print on
// std::cout goes to stderr (standard output carries the answers): use std::cout or std::cerr, not printf.
${INCLUDES}
// ---- ${BEGINS} ----
${comment.join('\n')}
${cppSignature(name, proto)} {
${stub ? `  ${stub}\n` : ''}}
// ---- ${ENDS} ----

namespace icg_harness {

${HELPERS}// One case: its answer's lines (without the end line). No name here is one of the 14 functions'.
std::string handle(const std::string& text) {
  answer.str(std::string());
  answer.clear();
  calls = 0;
  try {
    Reader in(text);
    std::string fn = in.word();
    if (fn != ${JSON.stringify(name)}) throw std::runtime_error("this program checks ${name}, not \\"" + fn.substr(0, 40) + "\\"");
${reads}
    ${pixels ? `${call};` : `give(${call});`}
    if (calls > kMaxPixels) throw Overflow{};
    return answer.str();
  } catch (const Overflow&) {
    return "overflow\\n";
  } catch (const std::exception& e) {
    return "error " + oneLine(describe(e)) + "\\n";
  } catch (const char* s) {
    return "error " + oneLine(s ? s : "a null const char*") + "\\n";
  } catch (const std::string& s) {
    return "error " + oneLine(s) + "\\n";
  } catch (int v) {
    return "error threw the int " + std::to_string(v) + "\\n";
  } catch (...) {
    return "error an exception that is not a std::exception\\n";
  }
}

${RUN}`;
}

/** The headers the harness uses and setPixel's declaration (the student may use them too). */
const INCLUDES = `#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <new>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

using Vec3 = std::array<double, 3>;
void setPixel(int x, int y);
`;

/** The harness's helpers: the pixel cap, the answer's printing (put, row, give), the case Reader, an exception's description. */
const HELPERS = `// What setPixel throws past the cap: no std::exception, so a catch of those lets it through.
struct Overflow {};
const long kMaxPixels = ${OUTPUT_LIMIT};
long calls = 0;
std::ostringstream answer;

// A number of any arithmetic type (a float, a long, a size_t too), or a yes/no.
template <class T>
void put(T v) {
  if constexpr (std::is_same_v<T, bool>) answer << (v ? "true" : "false");
  else if constexpr (std::is_integral_v<T>) answer << static_cast<long long>(v);
  else answer << static_cast<double>(v);
}
template <class C>
void row(const C& r) {
  const char* sep = "";
  for (const auto& x : r) answer << sep, put(x), sep = " ";
  answer << '\\n';
}
// What the function returned: a number or yes/no (a line), numbers (a line), rows (a line each),
// or an optional of those (null).
template <class T, std::enable_if_t<std::is_arithmetic_v<T>, int> = 0>
void give(T v) {
  put(v);
  answer << '\\n';
}
template <class C>
void rows(const C& v) {
  if constexpr (std::is_arithmetic_v<typename C::value_type>) row(v);
  else for (const auto& r : v) row(r);
}
template <class T, std::size_t N>
void give(const std::array<T, N>& v) { rows(v); }
template <class T>
void give(const std::vector<T>& v) { rows(v); }
template <class V>
void give(const std::optional<V>& v) {
  if (v) give(*v);
  else answer << "null\\n";
}

// The numbers of one case line, read in turn.
class Reader {
 public:
  explicit Reader(const std::string& text) : p_(text.c_str()) {}
  std::string word() {
    skip();
    const char* start = p_;
    while (*p_ && *p_ != ' ' && *p_ != '\\t' && *p_ != '\\r') ++p_;
    return std::string(start, p_);
  }
  double number() {
    skip();
    if (!*p_) throw std::runtime_error("the case line ended too soon");
    char* end = nullptr;
    double v = std::strtod(p_, &end);
    if (end == p_ || (*end && *end != ' ' && *end != '\\t' && *end != '\\r'))
      throw std::runtime_error("not a number in the case line: " + word());
    p_ = end;
    return v;
  }
  int integer() {
    double v = number();
    if (!(v == std::floor(v) && std::fabs(v) <= std::numeric_limits<int>::max()))
      throw std::runtime_error("not an int in the case line");
    return static_cast<int>(v);
  }
  template <class T, std::size_t N>
  std::array<T, N> array() {
    std::array<T, N> a{};
    for (auto& v : a) v = read<T>();
    return a;
  }
  std::array<std::array<double, 3>, 3> matrix3() { return {array<double, 3>(), array<double, 3>(), array<double, 3>()}; }
  template <class T, std::size_t N>
  std::vector<std::array<T, N>> list() {
    int n = integer();
    if (n < 0) throw std::runtime_error("a negative count in the case line");
    std::vector<std::array<T, N>> v;
    for (int i = 0; i < n; i++) v.push_back(array<T, N>());
    return v;
  }

 private:
  template <class T>
  T read() {
    if constexpr (std::is_same_v<T, int>) return integer();
    else return number();
  }
  void skip() {
    while (*p_ == ' ' || *p_ == '\\t' || *p_ == '\\r') ++p_;
  }
  const char* p_;
};

// The exception's kind and message, on one line.
std::string describe(const std::exception& e) {
  const char* kind = dynamic_cast<const std::out_of_range*>(&e)         ? "std::out_of_range"
                     : dynamic_cast<const std::invalid_argument*>(&e)   ? "std::invalid_argument"
                     : dynamic_cast<const std::domain_error*>(&e)       ? "std::domain_error"
                     : dynamic_cast<const std::length_error*>(&e)       ? "std::length_error"
                     : dynamic_cast<const std::logic_error*>(&e)        ? "std::logic_error"
                     : dynamic_cast<const std::overflow_error*>(&e)     ? "std::overflow_error"
                     : dynamic_cast<const std::range_error*>(&e)        ? "std::range_error"
                     : dynamic_cast<const std::runtime_error*>(&e)      ? "std::runtime_error"
                     : dynamic_cast<const std::bad_optional_access*>(&e) ? "std::bad_optional_access"
                     : dynamic_cast<const std::bad_alloc*>(&e)          ? "std::bad_alloc"
                                                                        : "std::exception";
  return std::string(kind) + ": " + e.what();
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\\n' || c == '\\r') c = ' ';
  return s.size() > 2000 ? s.substr(0, 2000) + "..." : s;
}

`;

/** The program's loop (ready, then one answer and end per case line), setPixel and main. */
const RUN = `int run() {
  std::ios::sync_with_stdio(false);
  // a printf of the student's then comes out at once, before its case's answer, and is told as such
  std::setvbuf(stdout, nullptr, _IONBF, 0);
  std::cin.tie(nullptr);
  std::ostream out(std::cout.rdbuf());
  std::cout.rdbuf(std::cerr.rdbuf());  // the student's std::cout goes to stderr
  answer.precision(17);  // as std::setprecision(17): every double read back exactly
  out << "ready\\n" << std::flush;
  std::string text;
  while (std::getline(std::cin, text)) out << handle(text) << "end\\n" << std::flush;
  return 0;
}

}  // namespace icg_harness

void setPixel(int x, int y) {
  if (++icg_harness::calls > icg_harness::kMaxPixels) throw icg_harness::Overflow{};
  icg_harness::answer << x << ' ' << y << '\\n';
}

int main() { return icg_harness::run(); }
`;

export const cpp: HarnessGenerator = {
  lang: 'cpp',
  file: (name) => `${name}.cpp`,
  build: (name) => `g++ -O2 -std=c++17 ${name}.cpp -o ${name}`,
  run: (name) => `./${name}`,
  generate,
};
