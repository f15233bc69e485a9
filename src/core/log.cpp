#include "core/log.hpp"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <memory>
#include <mutex>

namespace asymov::log {
namespace {

std::atomic<Level> gLevel{Level::kWarn};
std::mutex gMutex;
Sink gSink;  // guarded by gMutex

spdlog::logger& stderrLogger() {
  static std::shared_ptr<spdlog::logger> logger = [] {
    auto l = std::make_shared<spdlog::logger>("asymov", std::make_shared<spdlog::sinks::stderr_sink_mt>());
    l->set_pattern("[%l] %v");
    l->set_level(spdlog::level::trace);  // the level is ours (gLevel)
    return l;
  }();
  return *logger;
}

spdlog::level::level_enum toSpdlog(Level l) {
  switch (l) {
    case Level::kTrace: return spdlog::level::trace;
    case Level::kDebug: return spdlog::level::debug;
    case Level::kInfo: return spdlog::level::info;
    case Level::kWarn: return spdlog::level::warn;
    case Level::kError: return spdlog::level::err;
    case Level::kOff: return spdlog::level::off;
  }
  return spdlog::level::off;
}

}  // namespace

const char* toString(Level level) {
  switch (level) {
    case Level::kTrace: return "trace";
    case Level::kDebug: return "debug";
    case Level::kInfo: return "info";
    case Level::kWarn: return "warn";
    case Level::kError: return "error";
    case Level::kOff: return "off";
  }
  return "?";
}

std::optional<Level> levelFromName(std::string_view name) {
  for (Level l : {Level::kTrace, Level::kDebug, Level::kInfo, Level::kWarn, Level::kError, Level::kOff})
    if (name == toString(l)) return l;
  return std::nullopt;
}

void setLevel(Level level) { gLevel.store(level); }
Level level() { return gLevel.load(std::memory_order_relaxed); }

void setSink(Sink sink) {
  std::lock_guard lock(gMutex);
  gSink = std::move(sink);
}

void write(Level level, std::string_view message) {
  std::lock_guard lock(gMutex);
  if (gSink) {
    gSink(level, message);
    return;
  }
  stderrLogger().log(toSpdlog(level), "{}", message);
}

}  // namespace asymov::log
