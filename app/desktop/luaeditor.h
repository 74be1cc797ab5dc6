#pragma once
// The lesson editor's text: a QPlainTextEdit for Lua with line numbers, syntax highlighting
// (keywords, the lesson API's functions, strings, numbers, comments) and error marks: a line
// with an error gets a red mark in the gutter and a wavy underline, its message as tooltip.

#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QSyntaxHighlighter>
#include <QTextCharFormat>

#include <map>
#include <vector>

namespace hc {

class LuaHighlighter : public QSyntaxHighlighter {
public:
    explicit LuaHighlighter(QTextDocument* document);

protected:
    void highlightBlock(const QString& text) override;

private:
    struct Rule {
        QRegularExpression pattern;
        QTextCharFormat format;
    };
    std::vector<Rule> m_rules;
    QTextCharFormat m_string;
    QTextCharFormat m_comment;
};

class LuaEditor : public QPlainTextEdit {
    Q_OBJECT
public:
    explicit LuaEditor(QWidget* parent = nullptr);

    /// Marks `line` (1-based) with `message`; replaces the marks given before.
    void setErrors(const std::map<int, QString>& errors);
    void clearErrors() { setErrors({}); }
    /// The marked lines and their messages.
    const std::map<int, QString>& errors() const { return m_errors; }
    /// Puts the cursor at the start of `line` (1-based) and shows it.
    void goToLine(int line);
    /// The cursor's line, 1-based.
    int cursorLine() const;
    /// Inserts `text` as a line of its own at the cursor (after the current line when the
    /// cursor is inside text), indented like the current line; the cursor ends after it.
    void insertLine(const QString& text);
    /// Finds `text` from the cursor, forwards or backwards, wrapping around the end.
    bool find(const QString& text, bool backwards);

    int gutterWidth() const;
    void paintGutter(QPaintEvent* event);

protected:
    void resizeEvent(QResizeEvent* event) override;
    bool event(QEvent* event) override;

private:
    void updateGutter(const QRect& rect, int dy);
    void updateSelections();

    QWidget* m_gutter;
    LuaHighlighter* m_highlighter;
    std::map<int, QString> m_errors;
};

} // namespace hc
