// input_file.h — reading an input file (properties, images) whole, with a size limit (internal).
//
// Only regular files are read: a directory, FIFO, socket or device (/dev/zero, a terminal)
// is refused with what it is, before a byte is read, so an input that never ends cannot
// grow the process. A FIFO is refused too, as it can be read only once and may never end.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace swarmsim::input_file {

// the whole content of FILE, or nullopt with REASON saying why not: "no such file", "it is a
// directory", "it is a FIFO (named pipe)", "permission denied", "it is larger than 16 MiB"
std::optional<std::string> read(const std::filesystem::path& file, size_t maxBytes,
                                std::string& reason);

// "16 MiB", "64 KiB", "100 bytes"
std::string sizeText(size_t bytes);

}  // namespace swarmsim::input_file
