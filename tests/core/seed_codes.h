#pragma once
// The shipped content as the shape tests read it: the code field of every entry of one
// db/seed/*.tsv file, by name.

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace hc::test {

/// Name -> code (field 3) of every entry of db/seed/<file>; `#` lines are comments.
inline std::map<std::string, std::string> readSeedCodes(const std::string& file) {
    std::map<std::string, std::string> out;
    std::ifstream in(std::string(HANDCODE_SOURCE_DIR "/db/seed/") + file);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::vector<std::string> fields;
        std::stringstream s(line);
        std::string field;
        while (std::getline(s, field, '\t'))
            fields.push_back(field);
        if (fields.size() >= 3)
            out[fields[0]] = fields[2];
    }
    return out;
}

} // namespace hc::test
