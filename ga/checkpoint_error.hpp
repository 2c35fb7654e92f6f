#pragma once
// A checkpoint that cannot be resumed from (unreadable, truncated, not a
// checkpoint, another format version, or written by another run) or cannot
// be written (the disk refused it). It is a
// ConfigError that keeps the file apart from the reason, so a layer above ga/
// (which may not see sptune::InputError) can report it as bad input naming
// the file.
#include <string>
#include <utility>

#include "ga/config_error.hpp"

namespace sptune::ga {

class CheckpointError : public ConfigError {
 public:
  CheckpointError(std::string file, std::string reason)
      : ConfigError("checkpoint '" + file + "': " + reason), file_(std::move(file)), reason_(std::move(reason)) {}
  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string reason_;
};

}  // namespace sptune::ga
