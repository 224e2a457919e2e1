#pragma once
// A fast zlib stream (RFC 1950/1951) for rendered frames: LZ77 limited to two distances,
// the previous pixel and the pixel above, coded with one dynamic Huffman block.
//
// Rendered frames are mostly flat colour: runs of one pixel along a row and rows that repeat
// the row above. A general match finder (libdeflate at level 1) hashes every position to find
// them; here each position only compares with the two candidates, which is several times
// faster for a stream a little larger (bench/RESULTS.md, "renderer"). Any inflate decodes it.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace granbox::render {

// Appends to `out` the zlib stream of `data` (`size` bytes). `pixel` and `row` are the byte
// distances tried as matches (3 and 1 + 3 * width for an RGB PNG's filtered rows); a
// distance of 0 or above 32768 is not tried.
void append_zlib_runs(const std::uint8_t* data, std::size_t size, std::size_t pixel,
                      std::size_t row, std::vector<std::uint8_t>& out);

}  // namespace granbox::render
