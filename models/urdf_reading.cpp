#include "models/urdf_reading.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "core/error.hpp"

namespace jetddp {

namespace {

std::mutex g_console_mutex;

// Keeps urdfdom's first error message instead of printing it, for the lifetime of the object.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() : lock_(g_console_mutex), level_(console_bridge::getLogLevel()) {
    console_bridge::useOutputHandler(this);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  }
  ~CapturedLog() override {
    console_bridge::restorePreviousOutputHandler();
    console_bridge::setLogLevel(level_);
  }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel, const char*, int) override {
    if (first_.empty()) first_ = text;
  }
  const std::string& first() const { return first_; }

 private:
  std::lock_guard<std::mutex> lock_;
  console_bridge::LogLevel level_;
  std::string first_;
};

// What is wrong with the joint graph of a URDF, "" if nothing (or if the XML does not parse:
// urdfdom then says why). urdfdom 3 builds its tree with shared pointers before it checks it,
// so a joint that makes a link its own parent, or a cycle of joints, leaks the whole model
// (found by fuzzing: fuzz/regressions/urdf/); such graphs are refused before urdfdom sees them.
std::string jointGraphError(const std::string& xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.RootElement();
  if (robot == nullptr) return "";
  std::map<std::string, std::pair<std::string, std::string>> parent_of;  // child -> joint, parent
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j != nullptr;
       j = j->NextSiblingElement("joint")) {
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    const char* name = j->Attribute("name");
    const char* p = parent ? parent->Attribute("link") : nullptr;
    const char* c = child ? child->Attribute("link") : nullptr;
    if (name == nullptr || p == nullptr || c == nullptr) continue;  // urdfdom's to report
    if (std::string(p) == c)
      return concat("joint '", name, "' has link '", c, "' as both parent and child");
    const auto [it, fresh] = parent_of.try_emplace(c, name, p);
    if (!fresh)
      return concat("link '", c, "' is the child of two joints, '", it->second.first, "' and '",
                    name, "'");
  }
  for (const auto& [start, unused] : parent_of) {
    std::set<std::string> seen = {start};
    for (auto it = parent_of.find(start); it != parent_of.end();
         it = parent_of.find(it->second.second))
      if (!seen.insert(it->second.second).second)
        return concat("the joints form a cycle through link '", it->second.second, "'");
  }
  return "";
}

}  // namespace

std::string invalidXmlText(const std::string& text) {
  // TinyXML (urdfdom's parser and ours) reads past the end of a text that ends inside a UTF-8
  // sequence (found by fuzzing: fuzz/regressions/srdf/), and stops silently at a NUL byte.
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char b = bytes[i];
    const std::size_t length = b < 0x80                   ? 1
                               : (b >= 0xC2 && b <= 0xDF) ? 2
                               : (b >= 0xE0 && b <= 0xEF) ? 3
                               : (b >= 0xF0 && b <= 0xF4) ? 4
                                                          : 0;
    if (b == 0) return concat("byte ", i + 1, " is a NUL");
    if (length == 0 || i + length > text.size())
      return concat("byte ", i + 1, " is not valid UTF-8");
    for (std::size_t k = 1; k < length; ++k)
      if ((bytes[i + k] & 0xC0) != 0x80) return concat("byte ", i + k + 1, " is not valid UTF-8");
    i += length;
  }
  return "";
}

std::string readModelFile(const std::string& what, const std::string& path) {
  std::ifstream file(path);
  require(file.good(), what, " ", path, ": cannot open the file");
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

urdf::ModelInterfaceSharedPtr parseUrdfModel(const std::string& xml, std::string& error) {
  error = invalidXmlText(xml);
  if (error.empty()) error = jointGraphError(xml);
  if (!error.empty()) return nullptr;
  CapturedLog log;
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  error = model != nullptr || log.first().empty() ? std::string() : "urdfdom: " + log.first();
  return model;
}

}  // namespace jetddp
