#include "saltbed/io/output_file.hpp"

#include "saltbed/support/number_text.hpp"

#include <unistd.h>
#include <charconv>
#include <iostream>
#include <stdexcept>
#include <system_error>

namespace saltbed::io {

OutputFile::OutputFile(const std::string& path) : out_(&std::cout) {
  if (path.empty() || path == "-") return;
  std::error_code ignored;
  const auto status = std::filesystem::status(path, ignored);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    // A device or pipe (/dev/null, a FIFO) cannot be replaced by a rename:
    // write to it directly.
    file_.open(path, std::ios::binary);
    if (!file_) throw std::runtime_error("cannot open output " + path);
    out_ = &file_;
    return;
  }
  target_ = path;
  temporary_ = target_;
  temporary_ += ".partial-" + std::to_string(::getpid());
  file_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!file_) throw std::runtime_error("cannot create output file " + target_.string());
  out_ = &file_;
}

OutputFile::~OutputFile() {
  if (!target_.empty() && !committed_) {
    file_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void OutputFile::commit() {
  out_->flush();
  if (!*out_)
    throw std::runtime_error("writing output failed" +
                             (target_.empty() ? "" : ": " + target_.string()));
  if (target_.empty()) return;
  file_.close();
  std::filesystem::rename(temporary_, target_);
  committed_ = true;
}

std::string format_number(double value) {
  return shortest_text(value);
}

}  // namespace saltbed::io
