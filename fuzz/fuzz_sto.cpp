// The OpenSim storage (.sto/.mot) reader. A table that parses must also
// survive a write-read round trip unchanged (common/table.h).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/table.h"
#include "fuzz_support.h"

namespace {
bool sameNumber(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace stride;
    fuzz::loadsOrReportsInputError([&] {
        const Table t = parseSto(fuzz::bytes(data, size), "fuzz.sto");
        std::string written;
        try {
            written = formatSto(t);
        } catch (const std::invalid_argument&) {
            return;  // a name or comment the format cannot hold (see table.h)
        }
        const Table back = parseSto(written, "written.sto");
        bool same = back.columns == t.columns && back.rows.size() == t.rows.size();
        for (std::size_t r = 0; same && r < t.rows.size(); ++r)
            for (std::size_t c = 0; c < t.rows[r].size(); ++c) same = same && sameNumber(back.rows[r][c], t.rows[r][c]);
        if (!same) {
            std::fprintf(stderr, "finding: the table changed in a write-read round trip\n");
            std::abort();
        }
    });
    return 0;
}
