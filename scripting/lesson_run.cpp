#include "lesson_run.h"

#include "grading.h"
#include "lesson_api.h"

#include <lua.hpp>

namespace hc::scripting {

const char* stepName(StepKind kind) {
    switch (kind) {
    case StepKind::Say:
        return "say";
    case StepKind::View:
        return "view";
    case StepKind::Hand:
        return "hand";
    case StepKind::Show:
        return "show";
    case StepKind::Spell:
        return "spell";
    case StepKind::Play:
        return "play";
    case StepKind::Wait:
        return "wait";
    case StepKind::Ask:
        return "ask";
    case StepKind::Choose:
        return "choose";
    case StepKind::Reproduce:
        return "reproduce";
    case StepKind::Record:
        return "record";
    case StepKind::Finished:
        return "finished";
    case StepKind::Failed:
        return "failed";
    }
    return "?";
}

namespace {

// Opens the lesson API and seeds math.random; runs under lua_pcall.
int openApi(lua_State* L) {
    for (lua_CFunction open :
         {luaopenLesson, luaopenDisplay, luaopenQuiz, luaopenPick, luaopenRequire}) {
        lua_pushcfunction(L, open);
        lua_call(L, 0, 0);
    }
    auto& run = LessonRun::of(L);
    lua_getglobal(L, "math");
    lua_getfield(L, -1, "randomseed");
    lua_pushinteger(L, static_cast<lua_Integer>(run.random()() >> 1));
    lua_call(L, 1, 0);
    lua_pop(L, 1);
    // The lesson's coroutine, anchored in the registry so it is never collected.
    lua_State* thread = lua_newthread(L);
    lua_setfield(L, LUA_REGISTRYINDEX, "handcode.lesson");
    lua_pushlightuserdata(L, thread);
    return 1;
}

} // namespace

LessonRun::LessonRun(LessonHost& host, const RunOptions& options, std::string fileName)
    : m_host(host), m_options(options),
      m_sandbox(std::make_unique<Sandbox>(options.limits, std::move(fileName))),
      m_random(options.seed) {
    m_sandbox->owner = this;
    m_moduleDirs = options.moduleDirs ? *options.moduleDirs
                                      : moduleFolders(m_sandbox->chunkName());
}

LessonRun::~LessonRun() = default;

LessonRun& LessonRun::of(lua_State* L) {
    return *static_cast<LessonRun*>(Sandbox::of(L)->owner);
}

Result<std::unique_ptr<LessonRun>> LessonRun::load(std::string_view source, std::string fileName,
                                                   LessonHost& host, const RunOptions& options) {
    std::unique_ptr<LessonRun> run(new LessonRun(host, options, std::move(fileName)));
    Sandbox& box = *run->m_sandbox;
    if (!box.setup())
        return box.setup().error();
    lua_State* L = box.state();
    lua_pushcfunction(L, openApi);
    if (Status s = box.call(0, 1); !s)
        return s.error();
    run->m_thread = static_cast<lua_State*>(lua_touserdata(L, -1));
    lua_pop(L, 1);
    if (Status s = box.load(run->m_thread, source); !s)
        return s.error();
    return run;
}

Step LessonRun::next() {
    if (m_done)
        return m_end;
    if (m_question)
        skip();
    m_step.reset();
    m_stepReady = false;
    for (;;) {
        int results = 0;
        m_sandbox->startSlice();
        const int status = lua_resume(m_thread, m_sandbox->state(), 0, &results);
        if (status == LUA_YIELD) {
            lua_pop(m_thread, results);
            if (m_stepReady && m_step) {
                m_stepReady = false;
                Step step = std::move(*m_step);
                m_step.reset();
                return step;
            }
            continue; // a bare coroutine.yield() in the lesson's body: nothing to show
        }
        m_done = true;
        m_question.reset();
        m_end = Step{};
        if (status != LUA_OK) {
            m_end.kind = StepKind::Failed;
            m_end.error = m_sandbox->resumeError(m_thread, status);
            lua_resetthread(m_thread);
        } else if (std::optional<Error> broken = m_sandbox->brokenLimit()) {
            // The script caught the error of a broken limit (in a coroutine, under pcall)
            // and ended: it still broke the limit.
            m_end.kind = StepKind::Failed;
            m_end.error = std::move(*broken);
        }
        return m_end;
    }
}

Step& LessonRun::beginStep(StepKind kind) {
    m_building = Step{};
    m_building.kind = kind;
    m_hasQuestion = false;
    return m_building;
}

LessonRun::Question& LessonRun::beginQuestion(StepKind kind) {
    m_buildingQuestion = Question{};
    m_buildingQuestion.kind = kind;
    m_hasQuestion = true;
    return m_buildingQuestion;
}

int LessonRun::yieldStep(lua_State* L) {
    const char* what = stepName(m_building.kind);
    if (!isLessonThread(L))
        return luaL_error(L, "%s can only be called by the lesson itself, not in a coroutine",
                          what);
    if (headerOnly && !m_info)
        return luaL_error(L, "%s before lesson{...}: a lesson begins with its header", what);
    if (!lua_isyieldable(L))
        return luaL_error(L, "%s cannot be called here (inside a metamethod or a callback)", what);
    const auto kind = static_cast<lua_KContext>(m_building.kind);
    m_step = std::move(m_building);
    if (m_hasQuestion)
        m_question = std::move(m_buildingQuestion);
    m_stepReady = true;
    return lua_yieldk(L, 0, kind, [](lua_State* S, int status, lua_KContext ctx) {
        return resumeStep(S, status, static_cast<long>(ctx));
    });
}

bool LessonRun::commitInfo() {
    if (m_info)
        return false;
    m_info = std::move(draft);
    draft = LessonInfo{};
    return true;
}

bool LessonRun::resolveInto(Step& step, std::string_view what) {
    std::string text(what);
    if (std::optional<std::string> stored = m_host.codeOf(what))
        text = *stored;
    MotionOptions options;
    options.resolver = m_host.resolver();
    auto motion = parseMotion(text, options);
    if (!motion) {
        scratch = "not a library entry, and not a code: " + motion.error().describe();
        return false;
    }
    step.subject = std::string(what);
    step.code = motion->isAnimation() ? text : compact(motion->pose());
    step.motion = std::move(motion).value();
    return true;
}

std::optional<bool> LessonRun::moves(std::string_view what) {
    Step step;
    if (!resolveInto(step, what))
        return std::nullopt;
    return step.motion.isAnimation();
}

std::optional<Grade> LessonRun::answer(std::string_view text) {
    if (!m_question)
        return std::nullopt;
    return grade(text, false, nullptr);
}

std::optional<Grade> LessonRun::reproduced(const PoseVector& pose) {
    if (!m_question || m_question->kind != StepKind::Reproduce)
        return std::nullopt;
    return grade(compact(pose), false, &pose);
}

std::optional<Grade> LessonRun::skip() {
    if (!m_question)
        return std::nullopt;
    return grade("", true, nullptr);
}

Grade LessonRun::grade(std::string_view text, bool skipped, const PoseVector* pose) {
    const Question q = std::move(*m_question);
    m_question.reset();
    Grade g;
    g.skipped = skipped;
    g.given = skipped ? "" : std::string(text);
    if (q.kind == StepKind::Reproduce) {
        g.expected = compact(q.target);
        std::optional<PoseVector> made;
        if (pose) {
            made = *pose;
        } else if (!skipped) {
            ParseOptions options;
            options.resolver = m_host.resolver();
            auto parsed = parseCode(text, options);
            if (parsed)
                made = *parsed;
            else
                g.hint = "not a code: " + parsed.error().describe();
        }
        if (made) {
            const ShapeDistance d = compareShapes(q.target, *made);
            g.distanceMm = d.worstMm;
            g.ok = d.worstMm <= q.toleranceMm;
            if (d.worstMm >= 0.5)
                g.hint = d.hint();
        }
    } else {
        g.expected = q.accepted.empty() ? "" : q.accepted.front();
        if (q.kind == StepKind::Choose && !skipped) {
            // A choice may be given by its number.
            const std::string s(text);
            if (!s.empty() && s.size() < 3 && s.find_first_not_of("0123456789") == s.npos) {
                const std::size_t n = std::stoul(s);
                if (n >= 1 && n <= q.choices.size())
                    g.given = q.choices[n - 1];
            }
        }
        if (!skipped)
            for (const std::string& a : q.accepted)
                g.ok = g.ok || sameAnswer(g.given, a);
    }
    ++m_asked;
    m_ok += g.ok ? 1 : 0;
    m_grade = g;
    return g;
}

Result<LessonInfo> readLessonInfo(std::string_view source, const std::string& fileName,
                                  const SandboxLimits& limits) {
    auto header = readLessonHeader(source, fileName, limits);
    if (!header)
        return header.error();
    if (!*header)
        return Error{fileName + ":1: no lesson{...} header (a lesson begins with one)", 1};
    return **header;
}

Result<std::optional<LessonInfo>> readLessonHeader(std::string_view source,
                                                   const std::string& fileName,
                                                   const SandboxLimits& limits) {
    EmptyHost host;
    RunOptions options;
    options.limits = limits;
    auto run = LessonRun::load(source, fileName, host, options);
    if (!run)
        return run.error();
    (*run)->headerOnly = true;
    const Step step = (*run)->next();
    if (step.kind == StepKind::Failed)
        return step.error;
    return (*run)->info();
}

} // namespace hc::scripting
