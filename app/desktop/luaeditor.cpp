#include "luaeditor.h"

#include "lesson_api_list.h"

#include <QFontDatabase>
#include <QHelpEvent>
#include <QPainter>
#include <QRegularExpression>
#include <QTextBlock>
#include <QToolTip>

namespace hc {
namespace {

const QColor kErrorColor(0xc0, 0x39, 0x2b);

QTextCharFormat textFormat(const QColor& color, bool bold = false, bool italic = false) {
    QTextCharFormat f;
    f.setForeground(color);
    if (bold)
        f.setFontWeight(QFont::Bold);
    f.setFontItalic(italic);
    return f;
}

// The block states of multi-line strings and comments: [[...]] and --[[...]].
enum BlockState { kNormal = 0, kLongString = 1, kLongComment = 2 };

class Gutter : public QWidget {
public:
    explicit Gutter(LuaEditor* editor) : QWidget(editor), m_editor(editor) {}
    QSize sizeHint() const override { return {m_editor->gutterWidth(), 0}; }

protected:
    void paintEvent(QPaintEvent* event) override { m_editor->paintGutter(event); }

private:
    LuaEditor* m_editor;
};

} // namespace

LuaHighlighter::LuaHighlighter(QTextDocument* document) : QSyntaxHighlighter(document) {
    static const char* const kKeywords[] = {
        "and",      "break",  "do",   "else", "elseif", "end",  "false", "for",
        "function", "goto",   "if",   "in",   "local",  "nil",  "not",   "or",
        "repeat",   "return", "then", "true", "until",  "while"};
    QStringList keywords;
    for (const char* k : kKeywords)
        keywords << QString::fromLatin1(k);
    m_rules.push_back({QRegularExpression(QStringLiteral("\\b(%1)\\b").arg(keywords.join('|'))),
                       textFormat(QColor(0x6c, 0x34, 0x83), true)});
    QStringList api;
    for (const scripting::ApiFunction& f : scripting::lessonApiFunctions())
        api << QString::fromUtf8(f.name.data(), qsizetype(f.name.size()));
    m_rules.push_back(
        {QRegularExpression(QStringLiteral("\\b(%1)\\b(?=\\s*[({\"])").arg(api.join('|'))),
         textFormat(QColor(0x1f, 0x61, 0x8d), true)});
    m_rules.push_back({QRegularExpression(QStringLiteral(
                           "\\b(0[xX][0-9a-fA-F]+|\\d+(\\.\\d*)?([eE][-+]?\\d+)?)\\b")),
                       textFormat(QColor(0xa0, 0x40, 0x00))});
    m_string = textFormat(QColor(0x1e, 0x84, 0x49));
    m_comment = textFormat(QColor(0x80, 0x80, 0x80), false, true);
}

void LuaHighlighter::highlightBlock(const QString& text) {
    for (const Rule& r : m_rules)
        for (auto it = r.pattern.globalMatch(text); it.hasNext();) {
            const auto m = it.next();
            setFormat(int(m.capturedStart()), int(m.capturedLength()), r.format);
        }
    // Strings and comments last: they win over the words inside them.
    int i = 0;
    const int n = int(text.size());
    setCurrentBlockState(kNormal);
    // Formats a long bracket from `start` to its "]]" (searched from `from`); without one, to
    // the end of the block, which then carries `state` on to the next. Returns where the text
    // goes on, or -1 when the block ends inside the bracket.
    const auto longBracket = [&](int start, int from, const QTextCharFormat& f, int state) {
        const int close = int(text.indexOf(QLatin1String("]]"), from));
        if (close < 0) {
            setFormat(start, n - start, f);
            setCurrentBlockState(state);
            return -1;
        }
        setFormat(start, close + 2 - start, f);
        return close + 2;
    };
    if (previousBlockState() == kLongString || previousBlockState() == kLongComment) {
        const QTextCharFormat& f = previousBlockState() == kLongString ? m_string : m_comment;
        if ((i = longBracket(0, 0, f, previousBlockState())) < 0)
            return;
    }
    while (i < n) {
        const QChar c = text[i];
        if (c == '-' && text.mid(i, 2) == QLatin1String("--")) {
            if (text.mid(i + 2, 2) == QLatin1String("[[")) {
                if ((i = longBracket(i, i + 4, m_comment, kLongComment)) < 0)
                    return;
                continue;
            }
            setFormat(i, n - i, m_comment);
            return;
        }
        if (c == '"' || c == '\'') {
            int j = i + 1;
            while (j < n && text[j] != c)
                j += text[j] == '\\' ? 2 : 1;
            setFormat(i, std::min(j + 1, n) - i, m_string);
            i = j + 1;
            continue;
        }
        if (c == '[' && text.mid(i, 2) == QLatin1String("[[")) {
            if ((i = longBracket(i, i + 2, m_string, kLongString)) < 0)
                return;
            continue;
        }
        ++i;
    }
}

LuaEditor::LuaEditor(QWidget* parent)
    : QPlainTextEdit(parent), m_gutter(new Gutter(this)),
      m_highlighter(new LuaHighlighter(document())) {
    setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    setLineWrapMode(QPlainTextEdit::NoWrap);
    setTabStopDistance(fontMetrics().horizontalAdvance(QLatin1Char(' ')) * 2);
    connect(this, &QPlainTextEdit::blockCountChanged, this,
            [this] { setViewportMargins(gutterWidth(), 0, 0, 0); });
    connect(this, &QPlainTextEdit::updateRequest, this, &LuaEditor::updateGutter);
    connect(this, &QPlainTextEdit::cursorPositionChanged, this, &LuaEditor::updateSelections);
    setViewportMargins(gutterWidth(), 0, 0, 0);
    updateSelections();
}

int LuaEditor::gutterWidth() const {
    int digits = 1;
    for (int max = std::max(1, blockCount()); max >= 10; max /= 10)
        ++digits;
    return 14 + fontMetrics().horizontalAdvance(QLatin1Char('9')) * std::max(3, digits) + 6;
}

void LuaEditor::setErrors(const std::map<int, QString>& errors) {
    m_errors = errors;
    updateSelections();
    m_gutter->update();
}

void LuaEditor::goToLine(int line) {
    QTextBlock block = document()->findBlockByNumber(std::max(0, line - 1));
    if (!block.isValid())
        return;
    QTextCursor c(block);
    setTextCursor(c);
    centerCursor();
}

int LuaEditor::cursorLine() const {
    return textCursor().blockNumber() + 1;
}

void LuaEditor::insertLine(const QString& text) {
    QTextCursor c = textCursor();
    const QString current = c.block().text();
    const QString indent =
        current.left(current.size() - QString(current).remove(QRegularExpression("^\\s+")).size());
    c.beginEditBlock();
    if (current.trimmed().isEmpty()) {
        c.movePosition(QTextCursor::StartOfBlock);
        c.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
        c.insertText(indent + text);
    } else {
        c.movePosition(QTextCursor::EndOfBlock);
        c.insertText(QStringLiteral("\n") + indent + text);
    }
    c.endEditBlock();
    setTextCursor(c);
    ensureCursorVisible();
}

bool LuaEditor::find(const QString& text, bool backwards) {
    if (text.isEmpty())
        return false;
    const QTextDocument::FindFlags flags =
        backwards ? QTextDocument::FindBackward : QTextDocument::FindFlags();
    if (QPlainTextEdit::find(text, flags))
        return true;
    // Wrap around: from the other end.
    const QTextCursor keep = textCursor();
    QTextCursor c(document());
    c.movePosition(backwards ? QTextCursor::End : QTextCursor::Start);
    setTextCursor(c);
    if (QPlainTextEdit::find(text, flags))
        return true;
    setTextCursor(keep);
    return false;
}

void LuaEditor::resizeEvent(QResizeEvent* event) {
    QPlainTextEdit::resizeEvent(event);
    const QRect r = contentsRect();
    m_gutter->setGeometry(QRect(r.left(), r.top(), gutterWidth(), r.height()));
}

bool LuaEditor::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const QPoint at = viewport()->mapFrom(this, help->pos());
        const int line = cursorForPosition(at).blockNumber() + 1;
        if (auto it = m_errors.find(line); it != m_errors.end()) {
            QToolTip::showText(help->globalPos(), it->second, this);
            return true;
        }
        QToolTip::hideText();
    }
    return QPlainTextEdit::event(event);
}

void LuaEditor::updateGutter(const QRect& rect, int dy) {
    if (dy)
        m_gutter->scroll(0, dy);
    else
        m_gutter->update(0, rect.y(), m_gutter->width(), rect.height());
}

void LuaEditor::updateSelections() {
    QList<QTextEdit::ExtraSelection> selections;
    QTextEdit::ExtraSelection current;
    current.format.setBackground(QColor(0xf2, 0xf4, 0xf7));
    current.format.setProperty(QTextFormat::FullWidthSelection, true);
    current.cursor = textCursor();
    current.cursor.clearSelection();
    selections << current;
    for (const auto& [line, message] : m_errors) {
        QTextBlock block = document()->findBlockByNumber(line - 1);
        if (!block.isValid())
            continue;
        QTextEdit::ExtraSelection background;
        background.format.setBackground(QColor(0xfd, 0xed, 0xec));
        background.format.setProperty(QTextFormat::FullWidthSelection, true);
        background.cursor = QTextCursor(block);
        selections << background;
        QTextEdit::ExtraSelection underline;
        underline.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
        underline.format.setUnderlineColor(kErrorColor);
        underline.format.setToolTip(message);
        underline.cursor = QTextCursor(block);
        underline.cursor.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
        selections << underline;
    }
    setExtraSelections(selections);
}

void LuaEditor::paintGutter(QPaintEvent* event) {
    QPainter p(m_gutter);
    p.fillRect(event->rect(), QColor(0xf0, 0xf0, 0xf0));
    QTextBlock block = firstVisibleBlock();
    int top = qRound(blockBoundingGeometry(block).translated(contentOffset()).top());
    const int lineHeight = fontMetrics().height();
    const int current = textCursor().blockNumber();
    while (block.isValid() && top <= event->rect().bottom()) {
        const int bottom = top + qRound(blockBoundingRect(block).height());
        if (block.isVisible() && bottom >= event->rect().top()) {
            const int line = block.blockNumber() + 1;
            if (m_errors.count(line)) {
                p.setPen(Qt::NoPen);
                p.setBrush(kErrorColor);
                const int d = std::min(10, lineHeight - 4);
                p.drawEllipse(QRect(3, top + (lineHeight - d) / 2, d, d));
            }
            p.setPen(block.blockNumber() == current ? QColor(0x30, 0x30, 0x30)
                                                    : QColor(0x90, 0x90, 0x90));
            p.drawText(QRect(0, top, m_gutter->width() - 6, lineHeight), Qt::AlignRight,
                       QString::number(line));
        }
        block = block.next();
        top = bottom;
    }
}

} // namespace hc
