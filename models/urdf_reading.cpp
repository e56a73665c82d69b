#include "models/urdf_reading.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <mutex>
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

}  // namespace

std::string readModelFile(const std::string& what, const std::string& path) {
  std::ifstream file(path);
  require(file.good(), what, " ", path, ": cannot open the file");
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

urdf::ModelInterfaceSharedPtr parseUrdfModel(const std::string& xml, std::string& error) {
  CapturedLog log;
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  error = model != nullptr ? std::string() : log.first();
  return model;
}

}  // namespace jetddp
