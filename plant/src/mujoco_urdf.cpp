#include "mujoco_urdf.hpp"

#include <cstddef>
#include <stdexcept>
#include <string_view>

namespace pera::plant::detail {

namespace {

// "<name" or "</name", built with += (GCC 12 warns falsely on "<" + std::string chains).
std::string tag(const char* prefix, std::string_view name) {
  std::string out = prefix;
  out += name;
  return out;
}

// The start of the next element named `name` at or after `from` (`<name` followed by a space,
// '>' or '/', so that <robot> is not found in <robotx>), or npos.
std::size_t find_element(const std::string& text, std::string_view name, std::size_t from) {
  const std::string open = tag("<", name);
  for (std::size_t at = text.find(open, from); at != std::string::npos;
       at = text.find(open, at + 1)) {
    const std::size_t after = at + open.size();
    if (after >= text.size()) return std::string::npos;
    const char c = text[after];
    if (c == '>' || c == '/' || c == ' ' || c == '\t' || c == '\n' || c == '\r') return at;
  }
  return std::string::npos;
}

// Removes every element `name` with its content: `<name .../>` or `<name ...>...</name>`.
// URDF elements of one name do not nest, so the first closing tag ends the element.
void remove_elements(std::string& text, std::string_view name) {
  for (std::size_t at; (at = find_element(text, name, 0)) != std::string::npos;) {
    const std::size_t tag_end = text.find('>', at);
    if (tag_end == std::string::npos) {
      throw std::invalid_argument("unclosed " + tag("<", name) + "> tag");
    }
    std::size_t end = tag_end + 1;
    if (text[tag_end - 1] != '/') {
      const std::string close = tag("</", name);
      const std::size_t close_at = text.find(close, tag_end);
      const std::size_t close_end =
          close_at == std::string::npos ? close_at : text.find('>', close_at);
      if (close_end == std::string::npos) {
        std::string message = tag("<", name);
        message += "> without ";
        message += close;
        message += '>';
        throw std::invalid_argument(message);
      }
      end = close_end + 1;
    }
    text.erase(at, end - at);
  }
}

void remove_comments(std::string& text) {
  for (std::size_t at; (at = text.find("<!--")) != std::string::npos;) {
    const std::size_t end = text.find("-->", at + 4);
    if (end == std::string::npos) throw std::invalid_argument("unclosed XML comment");
    text.erase(at, end + 3 - at);
  }
}

}  // namespace

std::string mujoco_urdf_text(std::string text, bool keep_collisions) {
  remove_comments(text);
  remove_elements(text, "mujoco");
  if (!keep_collisions) remove_elements(text, "collision");
  const std::size_t robot = find_element(text, "robot", 0);
  const std::size_t robot_end = robot == std::string::npos ? robot : text.find('>', robot);
  if (robot_end == std::string::npos) throw std::invalid_argument("no <robot> element");
  text.insert(robot_end + 1,
              "<mujoco><compiler fusestatic=\"false\" discardvisual=\"true\""
              " inertiafromgeom=\"false\"/></mujoco>");
  return text;
}

}  // namespace pera::plant::detail
