#include "database/source_folders.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>

namespace s2d::database {

namespace fs = std::filesystem;

std::vector<fs::path> files_with(const fs::path& dir, std::initializer_list<const char*> extensions) {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (!e.is_regular_file()) continue;
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        for (const char* want : extensions)
            if (ext == want) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<fs::path> subfolders(const fs::path& dir) {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.is_directory()) out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

std::optional<ObjectClass> class_in_name(const std::string& name) {
    std::string word;
    auto try_word = [](std::string w) -> std::optional<ObjectClass> {
        if (w.empty()) return std::nullopt;
        if (auto c = parse_class(w)) return c;
        if (w.size() > 1 && w.back() == 's')
            if (auto c = parse_class(w.substr(0, w.size() - 1))) return c;
        if (w == "plane" || w == "planes" || w == "aeroplane" || w == "aeroplanes") return ObjectClass::Airplane;
        return std::nullopt;
    };
    for (char ch : name + " ") {
        if (std::isalpha(static_cast<unsigned char>(ch))) {
            word += char(std::tolower(static_cast<unsigned char>(ch)));
            continue;
        }
        if (auto c = try_word(word)) return c;
        word.clear();
    }
    return std::nullopt;
}

std::optional<ObjectClass> class_of(const fs::path& dir, const fs::path& root, std::optional<ObjectClass> asked) {
    if (asked) return asked;
    fs::path p = dir;
    for (int depth = 0; depth < 4; ++depth) {
        if (auto c = class_in_name(p.filename().string())) return c;
        if (p == root || !p.has_parent_path() || p.parent_path() == p) break;
        p = p.parent_path();
    }
    return class_in_name(fs::absolute(root).lexically_normal().filename().string());
}

std::vector<fs::path> find_units(const fs::path& root, const std::function<bool(const fs::path&)>& accept) {
    if (accept(root)) return {root};
    std::vector<fs::path> found;
    for (const fs::path& a : subfolders(root)) {
        if (accept(a)) {
            found.push_back(a);
            continue;
        }
        for (const fs::path& b : subfolders(a))
            if (accept(b)) found.push_back(b);
    }
    return found;
}

std::string contents_of(const fs::path& dir) {
    std::map<std::string, int> by_extension;
    std::vector<std::string> folders;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (e.is_directory())
            folders.push_back(e.path().filename().string() + "/");
        else
            ++by_extension[e.path().extension().empty() ? "(no extension)" : e.path().extension().string()];
    }
    std::sort(folders.begin(), folders.end());
    std::ostringstream out;
    bool first = true;
    for (const auto& [ext, n] : by_extension) {
        out << (first ? "" : ", ") << n << " " << ext << " file" << (n == 1 ? "" : "s");
        first = false;
    }
    if (!folders.empty()) {
        out << (first ? "" : ", ") << folders.size() << " folder" << (folders.size() == 1 ? "" : "s") << " (";
        for (size_t i = 0; i < folders.size() && i < 8; ++i) out << (i ? " " : "") << folders[i];
        if (folders.size() > 8) out << " ...";
        out << ")";
        first = false;
    }
    return first ? "nothing" : out.str();
}

std::string model_key(const fs::path& root, const fs::path& file) {
    fs::path name = fs::absolute(root).lexically_normal().filename() / fs::relative(file, root).replace_extension();
    return name.lexically_normal().generic_string();
}

}  // namespace s2d::database
