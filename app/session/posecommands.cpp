#include "posecommands.h"

#include <utility>

namespace hc {

namespace {

constexpr int kKeyStepId = 0x4843; // "HC": hotkey steps merge with each other only

bool sameState(const PoseState& a, const PoseState& b) {
    return a.pose == b.pose && a.profile.name == b.profile.name && a.profile.step == b.profile.step;
}

} // namespace

QString elideDescription(const QString& text, int max) {
    const QString s = text.simplified();
    return s.size() <= max ? s : s.left(max - 1) + QChar(0x2026);
}

PoseCommand::PoseCommand(Session* session, PoseState before, PoseState after,
                         const QString& description, char key, bool* applying)
    : m_session(session), m_before(std::move(before)), m_after(std::move(after)),
      m_description(description), m_key(key), m_applying(applying) {
    updateText();
}

void PoseCommand::updateText() {
    if (m_key == 0)
        setText(elideDescription(m_description));
    else if (m_presses == 1)
        setText(QStringLiteral("'%1'").arg(QChar(m_key)));
    else
        setText(QStringLiteral("'%1' \u00d7%2").arg(QChar(m_key)).arg(m_presses));
}

void PoseCommand::apply(const PoseState& state) {
    *m_applying = true;
    m_session->changePose(state.pose, state.profile, text());
    *m_applying = false;
}

void PoseCommand::undo() {
    apply(m_before);
    m_done = false;
}

void PoseCommand::redo() {
    if (!m_done)
        apply(m_after);
    m_done = true;
}

int PoseCommand::id() const {
    return m_key == 0 ? -1 : kKeyStepId;
}

bool PoseCommand::mergeWith(const QUndoCommand* other) {
    const auto* next = static_cast<const PoseCommand*>(other); // same id(): a PoseCommand
    if (next->m_key != m_key || !sameState(next->m_before, m_after))
        return false;
    m_after = next->m_after;
    m_presses += next->m_presses;
    updateText();
    // Pressing a key that cannot move any further leaves nothing to undo.
    setObsolete(sameState(m_before, m_after));
    return true;
}

PoseHistory::PoseHistory(Session* session, QObject* parent)
    : QObject(parent), m_session(session), m_stack(new QUndoStack(this)) {
    m_last = {session->pose(), session->profile()};
    connect(session, &Session::poseChanged, this, &PoseHistory::onPoseChanged);
}

void PoseHistory::clear() {
    m_stack->clear();
    m_last = {m_session->pose(), m_session->profile()};
}

void PoseHistory::setPaused(bool paused) {
    m_paused = paused;
    m_last = {m_session->pose(), m_session->profile()};
}

void PoseHistory::onPoseChanged(const PoseVector& pose, const QString& description) {
    PoseState now{pose, m_session->profile()};
    if (m_paused) {
        m_last = now;
        m_nextKey = 0;
        return;
    }
    const char key = std::exchange(m_nextKey, char(0));
    PoseState before = std::exchange(m_last, now);
    if (m_applying || sameState(before, now))
        return; // an undo/redo, or a change that changed nothing
    m_stack->push(new PoseCommand(m_session, std::move(before), std::move(now), description, key,
                                  &m_applying));
}

} // namespace hc
