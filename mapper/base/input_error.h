// InputError: the one exception for bad user input (a world file, a scenario, a log, a flag).
// It names the file, the 1-based line (0 when there is none, as for a flag) and the key, so the
// CLI can print one clear message and exit with status 2.
#ifndef ODOLAB_MAPPER_BASE_INPUT_ERROR_H_
#define ODOLAB_MAPPER_BASE_INPUT_ERROR_H_

#include <stdexcept>
#include <string>

namespace odolab::base {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, const std::string& message)
      : std::runtime_error(Format(file, line, key, message)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)),
        message_(message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  // The message without the file, line and key.
  const std::string& message() const { return message_; }

 private:
  // "worlds/x.yaml:12: obstacles[2].radius: must be > 0 (got -0.3)".
  static std::string Format(const std::string& file, int line, const std::string& key,
                            const std::string& message) {
    // Appends one piece at a time (g++ 12 warns falsely about chained operator+ here).
    std::string text;
    text.append(file);
    if (line > 0) text.append(":").append(std::to_string(line));
    text.append(": ");
    if (!key.empty()) text.append(key).append(": ");
    text.append(message);
    return text;
  }

  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
};

}  // namespace odolab::base

#endif  // ODOLAB_MAPPER_BASE_INPUT_ERROR_H_
