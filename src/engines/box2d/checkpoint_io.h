#pragma once
// The box2d engine's checkpoint bytes, in the one byte codec (core/byte_codec.h), with this
// engine's messages. Same machine and build reads what it wrote; every read is bounds-checked.
#include <string>

#include "core/byte_codec.h"

namespace granbox::b2checkpoint {

using Writer = ByteWriter;

class Reader : public ByteReader {
 public:
  explicit Reader(const std::string& bytes)
      : ByteReader(bytes, "box2d checkpoint: truncated state") {}
  void expect_end() const {
    if (!done()) fail("trailing bytes after the state");
  }
  [[noreturn]] static void fail(const std::string& why) {
    throw std::runtime_error("box2d checkpoint: " + why);
  }
};

}  // namespace granbox::b2checkpoint
