#include "app/shared_files.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

std::string findSharedFile(const std::string& relative) {
    namespace fs = std::filesystem;
    std::vector<fs::path> roots;
    if (const char* env = std::getenv("STRIDE_DATA_DIR")) roots.emplace_back(env);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) roots.push_back(exe.parent_path().parent_path() / "share" / "stride");
    roots.emplace_back(STRIDE_SOURCE_DIR);
    for (const fs::path& root : roots)
        if (fs::exists(root / relative, ec)) return (root / relative).string();
    return "";
}
