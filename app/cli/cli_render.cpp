// `render` and `sheet` (docs/spec.md §4.2): pictures of poses. Both need an OpenGL display
// (a desktop session, or Xvfb: `xvfb-run -a -s "-screen 0 1280x1024x24" handcode-cli ...`).
#include "cli_common.h"
#include "commands.h"

#include "code.h"
#include "contactsheet.h"
#include "handview.h"
#include "library.h"
#include "motion.h"
#include "offscreenrender.h"
#include "qtlog.h"
#include "text.h"

#include <QColor>
#include <QElapsedTimer>
#include <QFile>
#include <QGuiApplication>
#include <QString>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

namespace hc::cli {

const char kRenderUsage[] =
    "usage: handcode-cli render CODE -o FILE.png [--size WxH] [--view front|back|side|top]\n"
    "                           [--background COLOR|studio|transparent] [--tone NAME]\n"
    "                           [--left] [--joints] [--db FILE]\n"
    "\n"
    "Renders the default hand in the pose of CODE (any typed form, white space ignored)\n"
    "to a PNG image.\n"
    "\n"
    "options:\n"
    "  -o, --output FILE   the PNG file to write (required)\n"
    "  --size WxH          image size in pixels, or N for N x N (default 512x512)\n"
    "  --view NAME         front (the signer seen by the viewer, default), back (the\n"
    "                      signer's own view), side (from the thumb side), top\n"
    "  --background B      studio (soft grey gradient, default), transparent, or a colour\n"
    "                      such as white or #rrggbb\n"
    "  --tone NAME         skin tone: light, medium (default), tan, dark, deep\n"
    "  --left              a left hand (the mirror image)\n"
    "  --joints            teaching overlay: skeleton and DOF letters, see-through hand\n"
    "  --db FILE           library used to resolve ASL references such as 0B0\n"
    "  --help              show this help\n"
    "\n"
    "Needs an OpenGL display; on a server run it under Xvfb:\n"
    "  xvfb-run -a -s \"-screen 0 1280x1024x24\" handcode-cli render a4b3c3DhLm4n9o6pq5r9s6T -o "
    "v.png\n"
    "\n"
    "Exit status: 0 ok, 1 no display or the file cannot be written, 2 bad code or option.\n";

const char kSheetUsage[] =
    "usage: handcode-cli sheet -o FILE.png [--columns N] [--size WxH] [--title TEXT]\n"
    "                          [--input FILE] [--category C] [--view NAME] [--tone NAME]\n"
    "                          [--left] [--joints] [--db FILE] [NAME=CODE...]\n"
    "\n"
    "Renders a printable contact sheet: a titled grid with one picture per pose, its name\n"
    "below it and its compact code in small type, on white.\n"
    "\n"
    "options:\n"
    "  -o, --output FILE   the PNG file to write (required)\n"
    "  --columns N         pictures per row (default 4)\n"
    "  --size WxH          size of each picture, or N for N x N (default 256x256)\n"
    "  --title TEXT        the heading (default \"Handshapes\")\n"
    "  --input FILE        entries from a file: one `name<TAB>code` per line, or library\n"
    "                      export lines `name<TAB>category<TAB>code<TAB>notes`; blank lines\n"
    "                      and lines starting with # are skipped\n"
    "  --category C        the entries of category C of the library (--db FILE, or the\n"
    "                      user's library): fingerspelling, number, handshape,\n"
    "                      manipulative, gesture, custom (the default title names it)\n"
    "  --view, --tone, --left, --joints, --db   as for `render`\n"
    "  --help              show this help\n"
    "\n"
    "Entries from --input come first, then those of --category, then the NAME=CODE\n"
    "arguments. An animation (FRAME:CODE tokens) is shown by the key that differs most\n"
    "from its first key, with the first key faintly behind it and a circular arrow. Without\n"
    "--view, a hand that points at the viewer from the front (P, Q) is shown from the side,\n"
    "marked \"side view\". Needs an OpenGL display, like `render`.\n"
    "\n"
    "Exit status: 0 ok, 1 no display or the file cannot be written, 2 bad input.\n";

namespace {

std::optional<QSize> parseSize(const std::string& text) {
    const auto x = text.find_first_of("xX");
    auto number = [](const std::string& s) -> int {
        if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos)
            return -1;
        return std::stoi(s);
    };
    const int w = number(x == std::string::npos ? text : text.substr(0, x));
    const int h = x == std::string::npos ? w : number(text.substr(x + 1));
    if (w <= 0 || h <= 0)
        return std::nullopt;
    return QSize(w, h);
}

// Reads --view/--tone/--left/--joints; an error message on a bad value.
std::optional<std::string> parseAppearance(const Args& args, Appearance& out) {
    if (auto v = args.get("view")) {
        auto view = viewPresetFromName(*v);
        if (!view)
            return "unknown view '" + *v + "' (front, back, side, top)";
        out.view = *view;
    }
    if (auto t = args.get("tone")) {
        auto tone = skinToneFromName(*t);
        if (!tone)
            return "unknown tone '" + *t + "' (light, medium, tan, dark, deep)";
        out.tone = *tone;
    }
    if (args.has("left"))
        out.handedness = Handedness::Left;
    out.joints = args.has("joints");
    return std::nullopt;
}

// A QGuiApplication for rendering; a missing display is reported, not fatal. Qt's own log
// lines stay off stderr unless --verbose asks for them.
std::unique_ptr<QGuiApplication> makeApplication(char* program) {
    quietQtLog(!verbose(), "handcode-cli");
    useOffscreenFallback();
    static int argc = 1;
    static char* argv[] = {program, nullptr};
    return std::make_unique<QGuiApplication>(argc, argv);
}

// HANDCODE_STARTUP_TIMING=1: one line per stage on stderr, times from the start of the
// command (bench/startup/compare.sh, docs/rendering.md, "Start-up").
class StageClock {
public:
    StageClock() : m_on(qEnvironmentVariableIntValue("HANDCODE_STARTUP_TIMING") == 1) {
        m_clock.start();
    }
    void operator()(const std::string& stage) const {
        if (m_on)
            std::fprintf(stderr, "handcode-cli: %s after %lld ms\n", stage.c_str(),
                         static_cast<long long>(m_clock.elapsed()));
    }

private:
    bool m_on;
    QElapsedTimer m_clock;
};

bool isOpaque(const QImage& image) {
    if (!image.hasAlphaChannel())
        return true;
    const QImage argb = image.convertToFormat(QImage::Format_ARGB32);
    for (int y = 0; y < argb.height(); ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(argb.constScanLine(y));
        for (int x = 0; x < argb.width(); ++x)
            if (qAlpha(line[x]) != 255)
                return false;
    }
    return true;
}

int writePng(const Invocation& inv, const QImage& image, const std::string& file) {
    // An opaque picture is written as RGB, a quarter less data to compress. Quality 50 is
    // zlib level 4 in Qt's PNG writer: on the dithered studio background the default level
    // (6) takes about three times as long for a file some 10 % smaller.
    const QImage out = isOpaque(image) ? image.convertToFormat(QImage::Format_RGB32) : image;
    if (!out.save(QString::fromStdString(file), "PNG", 50))
        return inv.fail("cannot write '" + file + "'", kExitFailure);
    return kExitOk;
}

} // namespace

int runRender(const Invocation& inv) {
    const StageClock stage;
    const Args& args = inv.args;
    if (!args.has("output"))
        return inv.usageError("missing -o FILE.png");

    RenderOptions options;
    if (auto s = args.get("size")) {
        auto size = parseSize(*s);
        if (!size || size->width() < 16 || size->height() < 16 || size->width() > 4096 ||
            size->height() > 4096)
            return inv.usageError("bad --size '" + *s + "' (WxH, 16..4096)");
        options.size = *size;
    }
    if (auto err = parseAppearance(args, options.appearance))
        return inv.usageError(*err);
    if (auto b = args.get("background")) {
        if (*b == "transparent") {
            options.appearance.background = {Background::Kind::Transparent, {}};
        } else if (*b != "studio") {
            const QColor color = QColor::fromString(QString::fromStdString(*b));
            if (!color.isValid())
                return inv.usageError("bad --background '" + *b + "'");
            options.appearance.background = {Background::Kind::Solid, color};
        }
    }

    Result<PoseVector> pose = Error{};
    { // the library, if a reference opened it, is closed again before rendering
        auto resolver = openResolver(args);
        if (!resolver)
            return inv.fail(resolver.error(), kExitBadInput);
        ParseOptions parse;
        parse.line = 1;
        parse.resolver = &*resolver;
        pose = parseCode(args.positional[0], parse);
    }
    if (!pose)
        return inv.fail(pose.error(), kExitBadInput);

    prefetchHandMesh();
    stage("code parsed");
    auto app = makeApplication(inv.program);
    stage("application created");
    if (Status s = checkRenderingAvailable(); !s)
        return inv.fail(s.error());
    stage("OpenGL checked");
    auto renderer = std::make_unique<PoseRenderer>(options.size, options.supersample);
    stage("window shown");
    auto image = renderer->render(*pose, options.appearance);
    stage("captured (" + std::to_string(renderer->framesCaptured()) + " frames)");
    // From here the process ends with endProcess(): a Qt 3D window exists, and Qt 3D must
    // not be shut down (app/view/handview.h). Everything is written and closed by then.
    if (!image)
        endProcess(inv.fail(image.error()));
    const int status = writePng(inv, *image, *args.get("output"));
    stage("written");
    endProcess(status);
}

namespace {

struct SheetInput {
    std::vector<SheetEntry> entries;
    const AslResolver* resolver = nullptr;
};

// Parses `code` (starting at 0-based `column0` of line `line`) into an entry.
std::optional<Error> addEntry(SheetInput& in, const std::string& name, const std::string& field,
                              int line, int column0) {
    // A pose, or an animation shown by its most distinctive key.
    MotionOptions options;
    options.resolver = in.resolver;
    auto motion = parseMotion(field, options);
    if (!motion) {
        Error e = text::relocate(motion.error(), line, column0);
        e.message = "entry '" + name + "': " + e.message;
        return e;
    }
    const PoseVector pose = motion->still();
    SheetEntry entry;
    entry.name = QString::fromStdString(name);
    entry.code = QString::fromStdString(compact(pose));
    entry.pose = pose;
    // A sign that moves also shows where it starts from, faintly.
    if (motion->isAnimation() && !motion->animation().keys().empty() &&
        motion->animation().keys().front().pose != pose)
        entry.from = motion->animation().keys().front().pose;
    in.entries.push_back(std::move(entry));
    return std::nullopt;
}

std::optional<Error> readSheetFile(SheetInput& in, const std::string& file) {
    std::ifstream stream(file, std::ios::binary);
    if (!stream)
        return Error{"cannot read '" + file + "'"};
    const std::string content{std::istreambuf_iterator<char>(stream),
                              std::istreambuf_iterator<char>()};
    int number = 0;
    for (const std::string_view line : text::splitLines(content)) {
        ++number;
        if (line.empty() || line[0] == '#' ||
            line.find_first_not_of(" \t") == std::string_view::npos)
            continue;
        const std::vector<std::string_view> fields = text::splitTabs(line);
        if (fields.size() < 2)
            return Error{"expected name<TAB>code", number, int(line.size()) + 1};
        // name<TAB>code, or a library export line name<TAB>category<TAB>code<TAB>notes.
        const bool library = fields.size() >= 3;
        const std::string_view code = library ? fields[2] : fields[1];
        const int column0 = int(fields[0].size() + 1 + (library ? fields[1].size() + 1 : 0));
        if (auto err = addEntry(in, std::string(fields[0]), std::string(code), number, column0))
            return err;
    }
    return std::nullopt;
}

} // namespace

int runSheet(const Invocation& inv) {
    const Args& args = inv.args;
    if (!args.has("output"))
        return inv.usageError("missing -o FILE.png");

    SheetOptions options;
    if (auto s = args.get("size")) {
        auto size = parseSize(*s);
        if (!size || size->width() < 32 || size->height() < 32 || size->width() > 2048 ||
            size->height() > 2048)
            return inv.usageError("bad --size '" + *s + "' (WxH, 32..2048)");
        options.cellSize = *size;
    }
    if (auto c = args.get("columns")) {
        const auto size = parseSize(*c);
        if (!size || c->find_first_of("xX") != std::string::npos || size->width() > 64)
            return inv.usageError("bad --columns '" + *c + "' (1..64)");
        options.columns = size->width();
    }
    if (auto t = args.get("title"))
        options.title = QString::fromStdString(*t);
    if (auto err = parseAppearance(args, options.appearance))
        return inv.usageError(*err);
    // Without --view, a cell foreshortened from the front is shown from the side (marked).
    options.clearestViews = !args.has("view");

    std::optional<db::Category> category;
    if (auto c = args.get("category")) {
        category = db::categoryFromName(*c);
        if (!category)
            return inv.usageError("unknown category '" + *c + "' (" + db::categoryList() + ")");
    }
    // With --category the library is needed anyway: open it once, for the entries and for
    // the references in every code.
    std::unique_ptr<db::Library> library;
    Result<AslResolver> resolver = AslResolver{};
    if (category) {
        auto opened = db::openLibrary(args.get("db"));
        if (!opened)
            return inv.fail(opened.error(), kExitBadInput);
        library = std::move(opened).value();
        resolver = library->resolver();
    } else {
        resolver = openResolver(args);
    }
    if (!resolver)
        return inv.fail(resolver.error(), kExitBadInput);
    SheetInput in;
    in.resolver = &*resolver;
    if (auto file = args.get("input")) {
        if (auto err = readSheetFile(in, *file))
            return inv.fail(*err, kExitBadInput);
    }
    if (category) {
        auto entries = library->list(category);
        if (!entries)
            return inv.fail(entries.error(), kExitFailure);
        if (entries->empty())
            return inv.fail(Error{"the library has no entries of category '" +
                                  std::string(db::categoryName(*category)) + "'"},
                            kExitBadInput);
        for (const db::Entry& e : *entries)
            if (auto err = addEntry(in, e.name, e.code, 0, 0))
                return inv.fail(*err, kExitBadInput);
        if (!args.has("title")) {
            static const char* const kTitles[db::kCategoryCount] = {
                "Fingerspelling", "Numbers", "Handshapes", "Manipulative", "Gestures", "Custom"};
            options.title = QString::fromLatin1(kTitles[int(*category)]);
        }
    }
    for (std::size_t i = 0; i < args.positional.size(); ++i) {
        const std::string& a = args.positional[i];
        const auto eq = a.find('=');
        if (eq == std::string::npos || eq == 0)
            return inv.usageError("expected NAME=CODE, got '" + a + "'");
        if (auto err = addEntry(in, a.substr(0, eq), a.substr(eq + 1), 0, int(eq + 1)))
            return inv.fail(*err, kExitBadInput);
    }
    if (in.entries.empty())
        return inv.usageError(
            "no entries (give NAME=CODE arguments, --input FILE or --category C)");

    // Every code is parsed: the library is closed before rendering.
    in.resolver = nullptr;
    resolver = AslResolver{};
    library.reset();

    prefetchHandMesh();
    auto app = makeApplication(inv.program);
    auto image = renderContactSheet(in.entries, options);
    // Qt 3D must not be shut down (app/view/handview.h): the process ends here.
    if (!image)
        endProcess(inv.fail(image.error()));
    endProcess(writePng(inv, *image, *args.get("output")));
}

} // namespace hc::cli
