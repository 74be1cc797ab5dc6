#include "args.h"

#include <algorithm>

namespace hc::cli {

std::optional<std::string> parseArgs(int argc, char** argv, int first,
                                     const std::vector<std::string>& valued,
                                     const std::vector<std::string>& flags, Args& out) {
    auto contains = [](const std::vector<std::string>& v, const std::string& s) {
        return std::find(v.begin(), v.end(), s) != v.end();
    };
    bool onlyPositional = false;
    for (int i = first; i < argc; ++i) {
        std::string a = argv[i];
        if (onlyPositional || a.size() < 2 || a[0] != '-' ||
            (a[1] != '-' && a != "-h" && a != "-o")) {
            out.positional.push_back(a);
            continue;
        }
        if (a == "--") {
            onlyPositional = true;
            continue;
        }
        if (a == "-h" || a == "--help") {
            out.help = true;
            continue;
        }
        std::string name = a == "-o" ? "output" : a.substr(2);
        std::string value;
        bool hasValue = false;
        if (auto eq = name.find('='); eq != std::string::npos) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
            hasValue = true;
        }
        if (contains(valued, name)) {
            if (!hasValue) {
                if (i + 1 >= argc)
                    return "option --" + name + " needs a value";
                value = argv[++i];
            }
            out.options[name] = value;
        } else if (contains(flags, name) && !hasValue) {
            out.options[name] = "";
        } else {
            return "unknown option '" + a + "'";
        }
    }
    return std::nullopt;
}

} // namespace hc::cli
