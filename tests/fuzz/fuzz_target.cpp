// The libFuzzer entry point, built once per input kind (GBR_FUZZ_INPUT names it, see
// CMakeLists.txt). A broken property aborts, which libFuzzer records as a finding.
#include "fuzz_inputs.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    if (const auto violation = gbr::fuzz::runInput(GBR_FUZZ_INPUT, bytes)) {
        std::fprintf(stderr, "gbr fuzz (%s): %s\n", GBR_FUZZ_INPUT, violation->c_str());
        std::abort();
    }
    return 0;
}
