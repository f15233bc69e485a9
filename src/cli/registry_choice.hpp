#pragma once
// A CLI11 check that an option names an entry of a Registry (core/registry.hpp): the error says
// which names are valid, and the registry is the only list of them.
#include <CLI/CLI.hpp>

#include <string>

#include "core/registry.hpp"

namespace asymov::cli {

template <class Value>
CLI::Validator choiceOf(const Registry<Value>& registry) {
  return CLI::Validator(
      [&registry](std::string& name) {
        return registry.contains(name) ? std::string() : registry.unknownMessage(name);
      },
      "", registry.kind() + " name");
}

}  // namespace asymov::cli
