#pragma once
// Text crossing between core, db and scripting (UTF-8 std::string and std::string_view) and Qt.
// Qt Core only, so every front end over the session can use it.

#include <QString>

#include <string>
#include <string_view>

namespace hc {

/// The UTF-8 text `s` as a QString (the same as QString::fromStdString for a std::string).
inline QString qstr(std::string_view s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

/// The QString `s` as UTF-8 text for core, db and scripting.
inline std::string utf8(const QString& s) {
    return s.toUtf8().toStdString();
}

} // namespace hc
