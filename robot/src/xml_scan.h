#pragma once
// Internal to mrmha::robot: a flat scan of XML text (URDF, Collada) that
// hostile files cannot crash: the tags in order with their lines, and
// attributes read from a tag's body. The pre-scans use it to bound nesting and
// references before TinyXML or assimp see the data.

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string_view>

namespace mrmha::robot::detail {

struct XmlTag {
  std::string_view name;  // "node", "instance_node", ...; "!DOCTYPE", "?xml", ... for a declaration
  bool closing = false;
  bool self_closing = false;
  bool declaration = false;  // <!...> or <?...> (comments and CDATA are skipped, never reported)
  std::size_t line = 1;
  std::string_view body;  // the text between the name and '>'
};

inline std::optional<std::string_view> attribute(std::string_view body, std::string_view key) {
  std::size_t i = 0;
  while (i < body.size()) {
    const std::size_t k = body.find(key, i);
    if (k == std::string_view::npos) return std::nullopt;
    std::size_t j = k + key.size();
    const bool starts =
        k == 0 || body[k - 1] == ' ' || body[k - 1] == '\t' || body[k - 1] == '\n' || body[k - 1] == '\r';
    while (j < body.size() && (body[j] == ' ' || body[j] == '\t' || body[j] == '\n' || body[j] == '\r')) ++j;
    if (starts && j < body.size() && body[j] == '=') {
      ++j;
      while (j < body.size() && (body[j] == ' ' || body[j] == '\t' || body[j] == '\n' || body[j] == '\r')) ++j;
      if (j < body.size() && (body[j] == '"' || body[j] == '\'')) {
        const std::size_t e = body.find(body[j], j + 1);
        if (e == std::string_view::npos) return std::nullopt;
        return body.substr(j + 1, e - j - 1);
      }
    }
    i = k + key.size();
  }
  return std::nullopt;
}

/// Calls on_tag for every start tag, end tag and declaration of an XML text, in
/// order, with its line; comments and CDATA sections are skipped. No recursion,
/// no allocation: safe on hostile input of any nesting depth.
template <class F>
void for_each_tag(std::string_view xml, F&& on_tag) {
  std::size_t line = 1;
  std::size_t i = 0;
  const auto skip_to = [&](std::string_view end) {
    const std::size_t e = xml.find(end, i);
    const std::size_t stop = e == std::string_view::npos ? xml.size() : e + end.size();
    line += static_cast<std::size_t>(std::count(xml.begin() + static_cast<std::ptrdiff_t>(i),
                                                xml.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
    i = stop;
  };
  while (i < xml.size()) {
    if (xml[i] == '\n') ++line;
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      skip_to("-->");
      continue;
    }
    if (xml.compare(i, 9, "<![CDATA[") == 0) {
      skip_to("]]>");
      continue;
    }
    XmlTag tag;
    tag.line = line;
    tag.declaration = xml.compare(i, 2, "<!") == 0 || xml.compare(i, 2, "<?") == 0;
    ++i;
    if (i < xml.size() && xml[i] == '/') {
      tag.closing = true;
      ++i;
    }
    const std::size_t name_begin = i;
    while (i < xml.size() && xml[i] != '>' && xml[i] != '/' && xml[i] != ' ' && xml[i] != '\t' && xml[i] != '\n' &&
           xml[i] != '\r') {
      ++i;
    }
    tag.name = xml.substr(name_begin, i - name_begin);
    const std::size_t body_begin = i;
    char quote = 0;
    char prev = 0;
    while (i < xml.size() && (quote != 0 || xml[i] != '>')) {
      if (xml[i] == '\n') ++line;
      if (quote != 0) {
        if (xml[i] == quote) quote = 0;
      } else if (xml[i] == '"' || xml[i] == '\'') {
        quote = xml[i];
      }
      prev = xml[i];
      ++i;
    }
    tag.body = xml.substr(body_begin, i - body_begin);
    tag.self_closing = prev == '/';
    ++i;
    on_tag(tag);
  }
}

}  // namespace mrmha::robot::detail
