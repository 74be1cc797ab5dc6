#include "bookmarks.h"

#include "bookmarks_text.h"
#include "qtext.h"
#include "text.h"

#include <algorithm>

namespace hc {

Bookmarks::Bookmarks(QObject* parent) : QObject(parent) {}

void Bookmarks::setItems(std::vector<Bookmark> items) {
    if (items == m_items)
        return;
    m_items = std::move(items);
    touch();
}

int Bookmarks::insert(int row, const Bookmark& bookmark) {
    if (row < 0 || row > count())
        row = count();
    m_items.insert(m_items.begin() + row, bookmark);
    touch();
    return row;
}

bool Bookmarks::remove(int row) {
    if (row < 0 || row >= count())
        return false;
    m_items.erase(m_items.begin() + row);
    touch();
    return true;
}

bool Bookmarks::move(int from, int to) {
    if (from < 0 || from >= count())
        return false;
    to = std::clamp(to, 0, count() - 1);
    if (from == to)
        return true;
    Bookmark b = m_items[std::size_t(from)];
    m_items.erase(m_items.begin() + from);
    m_items.insert(m_items.begin() + to, std::move(b));
    touch();
    return true;
}

void Bookmarks::setCode(int row, const QString& code) {
    if (row < 0 || row >= count() || m_items[std::size_t(row)].code == code)
        return;
    m_items[std::size_t(row)].code = code;
    touch();
}

void Bookmarks::setName(int row, const QString& name) {
    const QString one = name.simplified(); // one line
    if (row < 0 || row >= count() || m_items[std::size_t(row)].name == one)
        return;
    m_items[std::size_t(row)].name = one;
    touch();
}

void Bookmarks::setChecked(int row, bool checked) {
    if (row < 0 || row >= count() || m_items[std::size_t(row)].checked == checked)
        return;
    m_items[std::size_t(row)].checked = checked;
    touch();
}

std::optional<Error> Bookmarks::problem(int row, const AslResolver* resolver) const {
    ParseOptions options;
    options.resolver = resolver;
    auto pose = parseCode(utf8(at(row).code), options);
    if (pose)
        return std::nullopt;
    return pose.error();
}

Result<PoseVector> Bookmarks::checkedSum(const AslResolver* resolver) const {
    PoseVector sum = neutralPose();
    for (int row = 0; row < count(); ++row) {
        if (!at(row).checked)
            continue;
        ParseOptions options;
        options.resolver = resolver;
        options.line = row + 1;
        auto pose = parseCode(utf8(at(row).code), options);
        if (!pose)
            return pose.error();
        auto added = add(sum, *pose);
        if (!added)
            return text::relocate(added.error(), row + 1);
        sum = *added;
    }
    return sum;
}

bool Bookmarks::anyChecked() const {
    return std::any_of(m_items.begin(), m_items.end(), [](const Bookmark& b) { return b.checked; });
}

QString Bookmarks::toText() const {
    std::vector<NamedCode> codes;
    codes.reserve(m_items.size());
    for (const Bookmark& b : m_items)
        codes.push_back({utf8(b.code.simplified().remove(QLatin1Char(' '))), utf8(b.name)});
    return QString::fromStdString(formatBookmarks(codes));
}

Status Bookmarks::loadText(const QString& text, const AslResolver* resolver) {
    auto tokens = parseBookmarks(utf8(text), resolver);
    if (!tokens)
        return tokens.error();
    std::vector<Bookmark> items;
    for (const BookmarkToken& t : *tokens)
        items.push_back({QString::fromStdString(t.code), false, QString::fromStdString(t.name)});
    m_items = std::move(items);
    emit changed();
    return Ok{};
}

void Bookmarks::markSaved() {
    if (!m_modified)
        return;
    m_modified = false;
    emit modifiedChanged(false);
}

void Bookmarks::touch() {
    emit changed();
    if (!m_modified) {
        m_modified = true;
        emit modifiedChanged(true);
    }
}

} // namespace hc
