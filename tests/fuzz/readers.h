#pragma once
// The binary and packing readers under fuzzing, each answering any input with a value or its
// documented refusal (std::runtime_error for a damaged checkpoint or snapshot, InputError for
// a packing file); anything else (another exception, a crash, undefined behaviour under the
// sanitizers) is a finding. Shared by the libFuzzer targets and fuzz_regression_test.
#include <string>
#include <string_view>

namespace granbox::fuzz {

// `body` is a checkpoint without its trailing checksum: the checksum of `body` is appended
// (so that inputs reach the decoder and the engines' restore, not only the checksum check),
// the checkpoint decoded, and its engine state restored into a dem and a box2d engine of a
// seven-disk packing, which then take a few steps.
void checkpoint_input(std::string_view body);

// `text` as a packing file, loaded and checked against the scene of the seven-disk packing.
void packing_input(std::string_view text);

// `bytes` as a snapshot file, once as they are and once sealed with their checksum.
void snapshot_input(std::string_view bytes);

// Seeds for the corpora (tests/fuzz/corpus-*): a real checkpoint body of each engine on the
// seven-disk packing, its packing file, and a snapshot of it.
std::string seed_checkpoint_body(const std::string& engine);
std::string seed_packing();
std::string seed_snapshot();

}  // namespace granbox::fuzz
