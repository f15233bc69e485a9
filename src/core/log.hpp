#pragma once
// The library's log: leveled messages (the search's choices at trace level, its milestones at
// debug) that go to standard error through spdlog, or to a sink the caller sets (a GUI, a
// Python callback, a test). Nothing is formatted unless its level is enabled.
//
//   log::setLevel(log::Level::kDebug);            // asymov -v
//   log::debug("step {}: learn {}", step, name);
//   log::setSink([](log::Level, std::string_view line) { ... });  // instead of stderr
#include <fmt/core.h>

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace asymov::log {

enum class Level { kTrace, kDebug, kInfo, kWarn, kError, kOff };
const char* toString(Level level);
std::optional<Level> levelFromName(std::string_view name);

// Messages below `level` are dropped (default: kWarn).
void setLevel(Level level);
Level level();
inline bool enabled(Level l) { return l >= level() && l != Level::kOff; }

using Sink = std::function<void(Level, std::string_view)>;
// Where enabled messages go; an empty sink restores standard error (spdlog).
void setSink(Sink sink);

void write(Level level, std::string_view message);

template <class... Args>
void trace(fmt::format_string<Args...> f, Args&&... args) {
  if (enabled(Level::kTrace)) write(Level::kTrace, fmt::format(f, std::forward<Args>(args)...));
}
template <class... Args>
void debug(fmt::format_string<Args...> f, Args&&... args) {
  if (enabled(Level::kDebug)) write(Level::kDebug, fmt::format(f, std::forward<Args>(args)...));
}
template <class... Args>
void info(fmt::format_string<Args...> f, Args&&... args) {
  if (enabled(Level::kInfo)) write(Level::kInfo, fmt::format(f, std::forward<Args>(args)...));
}
template <class... Args>
void warn(fmt::format_string<Args...> f, Args&&... args) {
  if (enabled(Level::kWarn)) write(Level::kWarn, fmt::format(f, std::forward<Args>(args)...));
}

}  // namespace asymov::log
