// SVG reader: pugixml for the XML, our own grammar for path data, transforms, numbers and colours.
#include <arcsweep/approx/svg.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include <pugixml.hpp>

namespace arcsweep::approx {

std::string to_hex(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}


namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// A number at the start of s (SVG number grammar); advances s past it.
std::optional<double> take_number(std::string_view& s) {
  std::size_t j = 0;
  if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
  std::size_t digits = 0;
  while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j, ++digits;
  if (j < s.size() && s[j] == '.') {
    ++j;
    while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j, ++digits;
  }
  if (digits == 0) return std::nullopt;
  if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
    std::size_t k = j + 1;
    if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
    if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
      while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
      j = k;
    }
  }
  const std::size_t from = s[0] == '+' ? 1 : 0;
  double v = 0;
  const auto r = std::from_chars(s.data() + from, s.data() + j, v);
  if (r.ec == std::errc::result_out_of_range) {
    const std::string copy(s.substr(0, j));
    v = std::strtod(copy.c_str(), nullptr);
  } else if (r.ec != std::errc()) {
    return std::nullopt;
  }
  if (!std::isfinite(v)) return std::nullopt;
  s.remove_prefix(j);
  return v;
}

void skip_comma_wsp(std::string_view& s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  if (!s.empty() && s.front() == ',') s.remove_prefix(1);
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
}

/// A list of numbers separated by comma-wsp (points="...", viewBox="...").
std::optional<std::vector<double>> number_list(std::string_view s) {
  std::vector<double> out;
  s = trim(s);
  while (!s.empty()) {
    auto v = take_number(s);
    if (!v) return std::nullopt;
    out.push_back(*v);
    skip_comma_wsp(s);
  }
  return out;
}

struct NamedColour {
  const char* name;
  Rgb rgb;
};
// The 148 CSS colour keywords (CSS Color Module Level 4, as SVG 1.1's list plus rebeccapurple).
constexpr NamedColour kNamedColours[] = {
    {"aliceblue", {240, 248, 255}}, {"antiquewhite", {250, 235, 215}}, {"aqua", {0, 255, 255}},
    {"aquamarine", {127, 255, 212}}, {"azure", {240, 255, 255}}, {"beige", {245, 245, 220}},
    {"bisque", {255, 228, 196}}, {"black", {0, 0, 0}}, {"blanchedalmond", {255, 235, 205}},
    {"blue", {0, 0, 255}}, {"blueviolet", {138, 43, 226}}, {"brown", {165, 42, 42}},
    {"burlywood", {222, 184, 135}}, {"cadetblue", {95, 158, 160}}, {"chartreuse", {127, 255, 0}},
    {"chocolate", {210, 105, 30}}, {"coral", {255, 127, 80}}, {"cornflowerblue", {100, 149, 237}},
    {"cornsilk", {255, 248, 220}}, {"crimson", {220, 20, 60}}, {"cyan", {0, 255, 255}},
    {"darkblue", {0, 0, 139}}, {"darkcyan", {0, 139, 139}}, {"darkgoldenrod", {184, 134, 11}},
    {"darkgray", {169, 169, 169}}, {"darkgreen", {0, 100, 0}}, {"darkgrey", {169, 169, 169}},
    {"darkkhaki", {189, 183, 107}}, {"darkmagenta", {139, 0, 139}}, {"darkolivegreen", {85, 107, 47}},
    {"darkorange", {255, 140, 0}}, {"darkorchid", {153, 50, 204}}, {"darkred", {139, 0, 0}},
    {"darksalmon", {233, 150, 122}}, {"darkseagreen", {143, 188, 143}}, {"darkslateblue", {72, 61, 139}},
    {"darkslategray", {47, 79, 79}}, {"darkslategrey", {47, 79, 79}}, {"darkturquoise", {0, 206, 209}},
    {"darkviolet", {148, 0, 211}}, {"deeppink", {255, 20, 147}}, {"deepskyblue", {0, 191, 255}},
    {"dimgray", {105, 105, 105}}, {"dimgrey", {105, 105, 105}}, {"dodgerblue", {30, 144, 255}},
    {"firebrick", {178, 34, 34}}, {"floralwhite", {255, 250, 240}}, {"forestgreen", {34, 139, 34}},
    {"fuchsia", {255, 0, 255}}, {"gainsboro", {220, 220, 220}}, {"ghostwhite", {248, 248, 255}},
    {"gold", {255, 215, 0}}, {"goldenrod", {218, 165, 32}}, {"gray", {128, 128, 128}},
    {"grey", {128, 128, 128}}, {"green", {0, 128, 0}}, {"greenyellow", {173, 255, 47}},
    {"honeydew", {240, 255, 240}}, {"hotpink", {255, 105, 180}}, {"indianred", {205, 92, 92}},
    {"indigo", {75, 0, 130}}, {"ivory", {255, 255, 240}}, {"khaki", {240, 230, 140}},
    {"lavender", {230, 230, 250}}, {"lavenderblush", {255, 240, 245}}, {"lawngreen", {124, 252, 0}},
    {"lemonchiffon", {255, 250, 205}}, {"lightblue", {173, 216, 230}}, {"lightcoral", {240, 128, 128}},
    {"lightcyan", {224, 255, 255}}, {"lightgoldenrodyellow", {250, 250, 210}},
    {"lightgray", {211, 211, 211}}, {"lightgreen", {144, 238, 144}}, {"lightgrey", {211, 211, 211}},
    {"lightpink", {255, 182, 193}}, {"lightsalmon", {255, 160, 122}}, {"lightseagreen", {32, 178, 170}},
    {"lightskyblue", {135, 206, 250}}, {"lightslategray", {119, 136, 153}},
    {"lightslategrey", {119, 136, 153}}, {"lightsteelblue", {176, 196, 222}},
    {"lightyellow", {255, 255, 224}}, {"lime", {0, 255, 0}}, {"limegreen", {50, 205, 50}},
    {"linen", {250, 240, 230}}, {"magenta", {255, 0, 255}}, {"maroon", {128, 0, 0}},
    {"mediumaquamarine", {102, 205, 170}}, {"mediumblue", {0, 0, 205}}, {"mediumorchid", {186, 85, 211}},
    {"mediumpurple", {147, 112, 219}}, {"mediumseagreen", {60, 179, 113}},
    {"mediumslateblue", {123, 104, 238}}, {"mediumspringgreen", {0, 250, 154}},
    {"mediumturquoise", {72, 209, 204}}, {"mediumvioletred", {199, 21, 133}},
    {"midnightblue", {25, 25, 112}}, {"mintcream", {245, 255, 250}}, {"mistyrose", {255, 228, 225}},
    {"moccasin", {255, 228, 181}}, {"navajowhite", {255, 222, 173}}, {"navy", {0, 0, 128}},
    {"oldlace", {253, 245, 230}}, {"olive", {128, 128, 0}}, {"olivedrab", {107, 142, 35}},
    {"orange", {255, 165, 0}}, {"orangered", {255, 69, 0}}, {"orchid", {218, 112, 214}},
    {"palegoldenrod", {238, 232, 170}}, {"palegreen", {152, 251, 152}}, {"paleturquoise", {175, 238, 238}},
    {"palevioletred", {219, 112, 147}}, {"papayawhip", {255, 239, 213}}, {"peachpuff", {255, 218, 185}},
    {"peru", {205, 133, 63}}, {"pink", {255, 192, 203}}, {"plum", {221, 160, 221}},
    {"powderblue", {176, 224, 230}}, {"purple", {128, 0, 128}}, {"rebeccapurple", {102, 51, 153}},
    {"red", {255, 0, 0}}, {"rosybrown", {188, 143, 143}}, {"royalblue", {65, 105, 225}},
    {"saddlebrown", {139, 69, 19}}, {"salmon", {250, 128, 114}}, {"sandybrown", {244, 164, 96}},
    {"seagreen", {46, 139, 87}}, {"seashell", {255, 245, 238}}, {"sienna", {160, 82, 45}},
    {"silver", {192, 192, 192}}, {"skyblue", {135, 206, 235}}, {"slateblue", {106, 90, 205}},
    {"slategray", {112, 128, 144}}, {"slategrey", {112, 128, 144}}, {"snow", {255, 250, 250}},
    {"springgreen", {0, 255, 127}}, {"steelblue", {70, 130, 180}}, {"tan", {210, 180, 140}},
    {"teal", {0, 128, 128}}, {"thistle", {216, 191, 216}}, {"tomato", {255, 99, 71}},
    {"turquoise", {64, 224, 208}}, {"violet", {238, 130, 238}}, {"wheat", {245, 222, 179}},
    {"white", {255, 255, 255}}, {"whitesmoke", {245, 245, 245}}, {"yellow", {255, 255, 0}},
    {"yellowgreen", {154, 205, 50}},
};

/// The style that inherits down the tree.
struct Style {
  enum class Paint { Colour, None, Current, Server };
  Paint fill = Paint::Colour;
  Rgb fill_rgb{};
  Rgb color{};  // currentColor
  FillRule rule = FillRule::NonZero;
  double fill_opacity = 1;
  double opacity = 1;  // product over the ancestors (not inherited in SVG; folded in here)
};

class Reader {
 public:
  Reader(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {
    for (std::size_t i = 0; i < text_.size(); ++i)
      if (text_[i] == '\n') newlines_.push_back(static_cast<std::ptrdiff_t>(i));
  }

  Result<Scene> run() {
    pugi::xml_document doc;
    const pugi::xml_parse_result res = doc.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!res) return Error{Error::Kind::Syntax, std::string("XML: ") + res.description(), name_, line_of(res.offset)};
    const pugi::xml_node root = doc.document_element();
    if (std::string_view(local_name(root)) != "svg")
      return Error{Error::Kind::Syntax, std::string("the root element is <") + root.name() + ">, not <svg>", name_, line_of(root.offset_debug())};
    for (const pugi::xpath_node& x : doc.select_nodes("//*[@id]")) ids_.emplace(x.node().attribute("id").value(), x.node());
    if (auto e = read_root(root)) return *e;
    Style style;
    if (auto e = group(root, Affine{}, style, 0)) return *e;
    return std::move(scene_);
  }

 private:
  long line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    return 1 + static_cast<long>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) - newlines_.begin());
  }
  Error error(const pugi::xml_node& n, const std::string& what, Error::Kind kind = Error::Kind::Syntax) const {
    return Error{kind, what, name_, line_of(n.offset_debug())};
  }
  void warn_once(const std::string& kind, const pugi::xml_node& n, const std::string& what) {
    if (!warned_.insert(kind).second) return;
    scene_.warnings.push_back(name_ + ":" + std::to_string(line_of(n.offset_debug())) + ": " + what);
  }
  static const char* local_name(const pugi::xml_node& n) {
    const char* s = n.name();
    if (const char* c = std::strchr(s, ':'); c && std::string_view(s, std::size_t(c - s)) == "svg") return c + 1;
    return s;
  }

  /// A percentage's reference length for a geometry attribute (SVG 1.1, 7.10): the viewport's
  /// width for x-like ones, its height for y-like ones, sqrt((w^2 + h^2) / 2) for r.
  double percent_base(std::string_view attr) const {
    if (attr == "r") return std::sqrt((vp_w_ * vp_w_ + vp_h_ * vp_h_) / 2);
    if (attr == "y" || attr == "cy" || attr == "ry" || attr == "y1" || attr == "y2" || attr == "height") return vp_h_;
    return vp_w_;
  }

  /// A length: a number with an optional unit (px, mm, cm, in, pt, pc, or % of the viewport: the
  /// root's viewBox, else its width and height).
  std::optional<Error> length(const pugi::xml_node& n, const char* attr, double& out, double fallback = 0) {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a) {
      out = fallback;
      return std::nullopt;
    }
    std::string_view s = trim(a.value());
    auto v = take_number(s);
    if (!v) return error(n, std::string("attribute ") + attr + "=\"" + a.value() + "\" is not a number");
    const std::string unit = lower(trim(s));
    double k = 1;
    if (unit.empty() || unit == "px") k = 1;
    else if (unit == "mm") k = 96 / 25.4;
    else if (unit == "cm") k = 96 / 2.54;
    else if (unit == "in") k = 96;
    else if (unit == "pt") k = 96.0 / 72;
    else if (unit == "pc") k = 16;
    else if (unit == "%") {
      if (in_root_)
        return error(n, std::string("attribute ") + attr + ": a percentage on the root <svg> refers to a viewport outside the file",
                     Error::Kind::Unsupported);
      if (!(vp_w_ > 0 && vp_h_ > 0))
        return error(n, std::string("attribute ") + attr + ": a percentage length needs a viewBox or a width and height on <svg>",
                     Error::Kind::Unsupported);
      k = percent_base(attr) / 100;
    }
    else return error(n, std::string("attribute ") + attr + "=\"" + a.value() + "\": unknown unit \"" + unit + "\"");
    out = *v * k;
    return std::nullopt;
  }

  std::optional<Error> read_root(const pugi::xml_node& root) {
    in_root_ = true;
    auto e = length(root, "width", scene_.width);
    if (!e) e = length(root, "height", scene_.height);
    in_root_ = false;
    if (e) return e;
    vp_w_ = scene_.width;
    vp_h_ = scene_.height;
    if (const auto vb = root.attribute("viewBox")) {
      auto v = number_list(vb.value());
      if (!v || v->size() != 4) return error(root, std::string("viewBox=\"") + vb.value() + "\" is not four numbers");
      if ((*v)[2] < 0 || (*v)[3] < 0) return error(root, "viewBox has a negative width or height", Error::Kind::Value);
      scene_.has_viewbox = true;
      std::copy(v->begin(), v->end(), scene_.viewbox);
      vp_w_ = (*v)[2];
      vp_h_ = (*v)[3];
    }
    return std::nullopt;
  }

  // -- style ------------------------------------------------------------------------------------

  /// The value of a property: from style="..." if given there, else the presentation attribute.
  static std::optional<std::string> property(const pugi::xml_node& n, const std::string& name) {
    if (const auto st = n.attribute("style")) {
      std::string_view s = st.value();
      std::optional<std::string> found;
      while (!s.empty()) {
        const std::size_t semi = s.find(';');
        const std::string_view decl = s.substr(0, semi);
        s = semi == std::string_view::npos ? std::string_view{} : s.substr(semi + 1);
        const std::size_t colon = decl.find(':');
        if (colon == std::string_view::npos) continue;
        if (lower(trim(decl.substr(0, colon))) == name) {
          std::string_view v = trim(decl.substr(colon + 1));
          if (const std::size_t imp = v.find("!important"); imp != std::string_view::npos) v = trim(v.substr(0, imp));
          found = std::string(v);
        }
      }
      if (found) return found;
    }
    if (const auto a = n.attribute(name.c_str())) return std::string(trim(a.value()));
    return std::nullopt;
  }

  std::optional<Rgb> colour(std::string_view v) const {
    const std::string s = lower(trim(v));
    if (s.size() == 4 && s[0] == '#') {
      Rgb c;
      unsigned x[3];
      for (int i = 0; i < 3; ++i) {
        const char h = s[std::size_t(i) + 1];
        if (!std::isxdigit(static_cast<unsigned char>(h))) return std::nullopt;
        x[i] = static_cast<unsigned>(std::stoul(std::string(1, h), nullptr, 16)) * 17;
      }
      c.r = std::uint8_t(x[0]), c.g = std::uint8_t(x[1]), c.b = std::uint8_t(x[2]);
      return c;
    }
    if (s.size() == 7 && s[0] == '#') {
      for (std::size_t i = 1; i < 7; ++i)
        if (!std::isxdigit(static_cast<unsigned char>(s[i]))) return std::nullopt;
      const unsigned long x = std::stoul(s.substr(1), nullptr, 16);
      return Rgb{std::uint8_t(x >> 16), std::uint8_t((x >> 8) & 255), std::uint8_t(x & 255)};
    }
    if (s.compare(0, 4, "rgb(") == 0 && s.back() == ')') {
      std::string_view body = std::string_view(s).substr(4, s.size() - 5);
      double ch[3];
      for (int i = 0; i < 3; ++i) {
        body = trim(body);
        auto x = take_number(body);
        if (!x) return std::nullopt;
        if (!body.empty() && body.front() == '%') {
          body.remove_prefix(1);
          *x = *x * 255 / 100;
        }
        ch[i] = std::clamp(std::round(*x), 0.0, 255.0);
        skip_comma_wsp(body);
      }
      if (!trim(body).empty()) return std::nullopt;
      return Rgb{std::uint8_t(ch[0]), std::uint8_t(ch[1]), std::uint8_t(ch[2])};
    }
    for (const auto& nc : kNamedColours)
      if (s == nc.name) return nc.rgb;
    return std::nullopt;
  }

  static std::optional<double> opacity_value(std::string_view v) {
    v = trim(v);
    auto x = take_number(v);
    if (!x) return std::nullopt;
    if (!v.empty() && v.front() == '%') {
      v.remove_prefix(1);
      *x /= 100;
    }
    if (!trim(v).empty()) return std::nullopt;
    return std::clamp(*x, 0.0, 1.0);
  }

  std::optional<Error> apply_style(const pugi::xml_node& n, Style& st) {
    if (auto c = property(n, "color"); c && *c != "inherit") {
      auto rgb = colour(*c);
      if (!rgb) return error(n, "color \"" + *c + "\" is not a colour this reader knows");
      st.color = *rgb;
    }
    if (auto f = property(n, "fill"); f && *f != "inherit") {
      const std::string v = lower(*f);
      if (v == "none" || v == "transparent") {
        st.fill = Style::Paint::None;
      } else if (v == "currentcolor") {
        st.fill = Style::Paint::Current;
      } else if (v.compare(0, 4, "url(") == 0) {
        // A paint server; a fallback colour after the url() is used if given.
        const std::size_t close = v.find(')');
        const std::string rest = close == std::string::npos ? "" : std::string(trim(std::string_view(v).substr(close + 1)));
        warn_once("paint-server", n, "paint servers (gradients, patterns) are not supported; filled with their fallback colour or grey");
        st.fill = Style::Paint::Colour;
        st.fill_rgb = Rgb{128, 128, 128};
        if (rest == "none") st.fill = Style::Paint::None;
        else if (auto rgb = colour(rest)) st.fill_rgb = *rgb;
      } else {
        auto rgb = colour(v);
        if (!rgb) return error(n, "fill \"" + *f + "\" is not a colour this reader knows");
        st.fill = Style::Paint::Colour;
        st.fill_rgb = *rgb;
      }
    }
    if (auto r = property(n, "fill-rule"); r && *r != "inherit") {
      if (*r == "evenodd") st.rule = FillRule::EvenOdd;
      else if (*r == "nonzero") st.rule = FillRule::NonZero;
      else return error(n, "fill-rule \"" + *r + "\" is neither nonzero nor evenodd");
    }
    if (auto o = property(n, "fill-opacity"); o && *o != "inherit") {
      auto x = opacity_value(*o);
      if (!x) return error(n, "fill-opacity \"" + *o + "\" is not a number");
      st.fill_opacity = *x;
    }
    if (auto o = property(n, "opacity"); o && *o != "inherit") {
      auto x = opacity_value(*o);
      if (!x) return error(n, "opacity \"" + *o + "\" is not a number");
      st.opacity *= *x;
    }
    if (property(n, "clip-path") || property(n, "mask") || property(n, "filter"))
      warn_once("clip", n, "clip-path, mask and filter are not supported; ignored");
    return std::nullopt;
  }

  // -- transforms -------------------------------------------------------------------------------

  std::optional<Error> transform(const pugi::xml_node& n, Affine& m) {
    const auto attr = n.attribute("transform");
    if (!attr) return std::nullopt;
    std::string_view s = trim(attr.value());
    auto bad = [&](const std::string& what) { return error(n, "transform=\"" + std::string(attr.value()) + "\": " + what); };
    while (!s.empty()) {
      std::size_t k = 0;
      while (k < s.size() && std::isalpha(static_cast<unsigned char>(s[k]))) ++k;
      const std::string fn(s.substr(0, k));
      s.remove_prefix(k);
      s = trim(s);
      if (fn.empty() || s.empty() || s.front() != '(') return bad("expected a transform function");
      s.remove_prefix(1);
      std::vector<double> a;
      for (;;) {
        while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
        if (!s.empty() && s.front() == ')') break;
        auto v = take_number(s);
        if (!v) return bad("expected a number in " + fn + "()");
        a.push_back(*v);
        skip_comma_wsp(s);
      }
      s.remove_prefix(1);  // ')'
      Affine t;
      const std::size_t na = a.size();
      if (fn == "matrix" && na == 6) t = Affine{a[0], a[1], a[2], a[3], a[4], a[5]};
      else if (fn == "translate" && (na == 1 || na == 2)) t = Affine::translate(a[0], na == 2 ? a[1] : 0);
      else if (fn == "scale" && (na == 1 || na == 2)) t = Affine::scale(a[0], na == 2 ? a[1] : a[0]);
      else if (fn == "rotate" && na == 1) t = Affine::rotate_deg(a[0]);
      else if (fn == "rotate" && na == 3)
        t = Affine::translate(a[1], a[2]) * Affine::rotate_deg(a[0]) * Affine::translate(-a[1], -a[2]);
      else if (fn == "skewX" && na == 1) t = Affine::skew_x_deg(a[0]);
      else if (fn == "skewY" && na == 1) t = Affine::skew_y_deg(a[0]);
      else return bad(fn + "() with " + std::to_string(na) + " arguments is not a transform");
      m = m * t;
      skip_comma_wsp(s);
    }
    return std::nullopt;
  }

  // -- the tree ---------------------------------------------------------------------------------

  std::optional<Error> group(const pugi::xml_node& g, const Affine& m, const Style& st, int depth) {
    for (pugi::xml_node c = g.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element) continue;
      if (auto e = element(c, m, st, depth)) return e;
    }
    return std::nullopt;
  }

  /// One element under its parent's transform and style: skipped (not drawn, foreign, display
  /// none), a container (its children), a <use>, or a shape read into a filled path.
  std::optional<Error> element(const pugi::xml_node& n, const Affine& parent, const Style& parent_style, int depth) {
    const std::string name = local_name(n);
    static const std::set<std::string> kSilent = {"title", "desc", "metadata", "defs", "symbol", "linearGradient",
                                                  "radialGradient", "pattern", "clipPath", "mask", "marker", "filter"};
    if (kSilent.count(name) || std::strchr(n.name(), ':')) return std::nullopt;  // not drawn / foreign
    if (depth > 64) return error(n, "elements nested more than 64 deep (or a <use> cycle)", Error::Kind::Unsupported);
    Affine m = parent;
    if (auto e = transform(n, m)) return e;
    Style st = parent_style;
    if (auto e = apply_style(n, st)) return e;
    if (const auto d = property(n, "display"); d && *d == "none") return std::nullopt;
    if (name == "g" || name == "a" || name == "switch") return group(n, m, st, depth + 1);
    if (name == "svg") {
      warn_once("nested-svg", n, "nested <svg>: its x/y/viewBox viewport is ignored (drawn as a group)");
      return group(n, m, st, depth + 1);
    }
    if (name == "use") return use(n, m, st, depth);
    Shape shape;
    if (auto e = read_shape(n, name, m, shape)) return e;
    if (!shape.drawn) return std::nullopt;
    return add_filled_path(n, name, m, st, shape);
  }

  // -- shapes -------------------------------------------------------------------------------------

  /// The geometry of a <path> or basic shape: path commands in user units, or a whole circle
  /// already in document coordinates (kept exact rather than cut into arcs). `drawn` false: the
  /// element draws nothing (zero size, or not supported and warned about).
  struct Shape {
    std::vector<PathCommand> commands;
    std::optional<PathCurve> circle;
    bool drawn = true;
  };

  std::optional<Error> read_shape(const pugi::xml_node& n, const std::string& name, const Affine& m, Shape& shape) {
    if (name == "path") return path_shape(n, shape);
    if (name == "rect") return rect_shape(n, shape);
    if (name == "circle" || name == "ellipse") return ellipse_shape(n, name, m, shape);
    if (name == "line") return line_shape(n, shape);
    if (name == "polygon" || name == "polyline") return poly_shape(n, name, shape);
    warn_once("element:" + name, n, "<" + name + "> is not supported; ignored");
    shape.drawn = false;
    return std::nullopt;
  }

  std::optional<Error> path_shape(const pugi::xml_node& n, Shape& shape) {
    auto parsed = parse_path_data(n.attribute("d").value());
    if (!parsed) {
      Error e = parsed.error();
      e.file = name_;
      e.line = line_of(n.offset_debug());
      return e;
    }
    shape.commands = std::move(parsed).value();
    return std::nullopt;
  }

  /// A rectangle, with rounded corners where rx or ry is given (the other defaults to it, both
  /// clamped to half the side, SVG 1.1 9.2).
  std::optional<Error> rect_shape(const pugi::xml_node& n, Shape& shape) {
    double x, y, w, h, rx, ry;
    for (auto [attr, out] : {std::pair{"x", &x}, {"y", &y}, {"width", &w}, {"height", &h}})
      if (auto e = length(n, attr, *out)) return e;
    if (w < 0 || h < 0) return error(n, "<rect> with a negative width or height", Error::Kind::Value);
    if (w == 0 || h == 0) {  // not rendered (SVG)
      shape.drawn = false;
      return std::nullopt;
    }
    const bool has_rx = bool(n.attribute("rx")), has_ry = bool(n.attribute("ry"));
    if (auto e = length(n, "rx", rx)) return e;
    if (auto e = length(n, "ry", ry)) return e;
    if (rx < 0 || ry < 0) return error(n, "<rect> with a negative rx or ry", Error::Kind::Value);
    if (has_rx && !has_ry) ry = rx;
    if (has_ry && !has_rx) rx = ry;
    rx = std::min(rx, w / 2);
    ry = std::min(ry, h / 2);
    if (rx == 0 || ry == 0) {
      shape.commands = {{'M', {x, y}}, {'H', {x + w}}, {'V', {y + h}}, {'H', {x}}, {'Z', {}}};
    } else {
      shape.commands = {{'M', {x + rx, y}},
                        {'H', {x + w - rx}},
                        {'A', {rx, ry, 0, 0, 1, x + w, y + ry}},
                        {'V', {y + h - ry}},
                        {'A', {rx, ry, 0, 0, 1, x + w - rx, y + h}},
                        {'H', {x + rx}},
                        {'A', {rx, ry, 0, 0, 1, x, y + h - ry}},
                        {'V', {y + ry}},
                        {'A', {rx, ry, 0, 0, 1, x + rx, y}},
                        {'Z', {}}};
    }
    return std::nullopt;
  }

  /// A <circle> or <ellipse>: a whole circle when it stays one under the transform (a similarity),
  /// else two elliptical arcs.
  std::optional<Error> ellipse_shape(const pugi::xml_node& n, const std::string& name, const Affine& m, Shape& shape) {
    double cx, cy, rx, ry;
    if (auto e = length(n, "cx", cx)) return e;
    if (auto e = length(n, "cy", cy)) return e;
    if (name == "circle") {
      if (auto e = length(n, "r", rx)) return e;
      ry = rx;
    } else {
      if (auto e = length(n, "rx", rx)) return e;
      if (auto e = length(n, "ry", ry)) return e;
    }
    if (rx < 0 || ry < 0) return error(n, "<" + name + "> with a negative radius", Error::Kind::Value);
    if (rx == 0 || ry == 0) {
      shape.drawn = false;
      return std::nullopt;
    }
    if (rx == ry && m.is_similarity()) {
      PathCurve p;
      p.kind = CurveKind::Circle;
      p.centre = m.apply({cx, cy});
      p.radius = rx * m.similarity_scale();
      p.from = p.to = Point{p.centre.x + p.radius, p.centre.y};
      if (!is_finite(p.centre) || !std::isfinite(p.radius)) return error(n, "circle not finite after the transform", Error::Kind::Value);
      shape.circle = p;
    } else {
      shape.commands = {{'M', {cx + rx, cy}}, {'A', {rx, ry, 0, 1, 1, cx - rx, cy}}, {'A', {rx, ry, 0, 1, 1, cx + rx, cy}}, {'Z', {}}};
    }
    return std::nullopt;
  }

  std::optional<Error> line_shape(const pugi::xml_node& n, Shape& shape) {
    double x1, y1, x2, y2;
    for (auto [attr, out] : {std::pair{"x1", &x1}, {"y1", &y1}, {"x2", &x2}, {"y2", &y2}})
      if (auto e = length(n, attr, *out)) return e;
    shape.commands = {{'M', {x1, y1}}, {'L', {x2, y2}}};
    return std::nullopt;
  }

  std::optional<Error> poly_shape(const pugi::xml_node& n, const std::string& name, Shape& shape) {
    auto v = number_list(n.attribute("points").value());
    if (!v) return error(n, "points=\"...\" is not a list of numbers");
    if (v->size() % 2 == 1) v->pop_back();  // SVG: an odd count drops the last number (and reports)
    for (std::size_t i = 0; i + 1 < v->size(); i += 2) shape.commands.push_back({i == 0 ? 'M' : 'L', {(*v)[i], (*v)[i + 1]}});
    if (name == "polygon" && !shape.commands.empty()) shape.commands.push_back({'Z', {}});
    return std::nullopt;
  }

  /// The shape's fill (strokes are warned about, not drawn): counted when it paints nothing,
  /// else its subpaths in document coordinates with colour, opacity, rule and where it came from.
  std::optional<Error> add_filled_path(const pugi::xml_node& n, const std::string& name, const Affine& m, const Style& st,
                                       const Shape& shape) {
    if (property(n, "stroke").value_or("none") != "none") warn_once("stroke", n, "strokes are not approximated (fills only)");
    if (st.fill == Style::Paint::None || st.opacity * st.fill_opacity == 0) {
      ++scene_.unfilled;
      return std::nullopt;
    }
    FilledPath fp;
    if (shape.circle) {
      fp.subpaths.push_back(Subpath{{*shape.circle}});
    } else {
      auto sub = build_subpaths(shape.commands, m, &scene_.build);
      if (!sub) return error(n, sub.error().message, sub.error().kind);
      fp.subpaths = std::move(sub).value();
    }
    fp.fill = st.fill == Style::Paint::Current ? st.color : st.fill_rgb;
    fp.opacity = st.opacity * st.fill_opacity;
    fp.rule = st.rule;
    fp.element = name;
    fp.id = n.attribute("id").value();
    fp.line = line_of(n.offset_debug());
    if (!fp.subpaths.empty()) scene_.paths.push_back(std::move(fp));
    return std::nullopt;
  }

  // -- references ---------------------------------------------------------------------------------

  std::optional<Error> use(const pugi::xml_node& n, const Affine& m, const Style& st, int depth) {
    auto href = n.attribute("href");
    if (!href) href = n.attribute("xlink:href");
    const std::string ref = href.value();
    if (ref.size() < 2 || ref[0] != '#') return error(n, "<use> without a local reference href=\"#id\"", Error::Kind::Unsupported);
    const auto it = ids_.find(ref.substr(1));
    if (it == ids_.end()) return error(n, "<use> refers to \"" + ref + "\", which no element has as id", Error::Kind::Value);
    double x, y;
    if (auto e = length(n, "x", x)) return e;
    if (auto e = length(n, "y", y)) return e;
    const std::string target = local_name(it->second);
    if (target == "symbol") return group(it->second, m * Affine::translate(x, y), st, depth + 1);
    return element(it->second, m * Affine::translate(x, y), st, depth + 1);
  }

  std::string_view text_;
  std::string name_;
  std::vector<std::ptrdiff_t> newlines_;
  std::map<std::string, pugi::xml_node> ids_;
  std::set<std::string> warned_;
  Scene scene_;
  double vp_w_ = 0, vp_h_ = 0;  // the viewport percentages refer to (0: none given)
  bool in_root_ = false;
};

}  // namespace

Result<Scene> read_svg(std::string_view text, const std::string& name) { return Reader(text, name).run(); }

Result<Scene> read_svg_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{Error::Kind::Io, "cannot open file", path, 0};
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Error{Error::Kind::Io, "cannot read file", path, 0};
  return read_svg(text, path);
}

}  // namespace arcsweep::approx
