// handcode-cli export: a pose, an animation, a spelled word or a category as glTF or BVH for
// other 3D packages (docs/spec.md §4.2, docs/interop.md).

#include "cli_common.h"
#include "commands.h"

#include "export.h"
#include "library.h"

#include <cstdio>
#include <memory>
#include <string>

namespace hc::cli {

const char kExportUsage[] =
    "usage: handcode-cli export --format gltf|glb|bvh (SOURCE | --spell WORD | --category C)\n"
    "                           -o FILE [--left] [--db FILE] [--lps N] [--fps N]\n"
    "\n"
    "Writes the default hand, its skeleton and its motion for other 3D packages. SOURCE is\n"
    "the name of a library entry (case-insensitive; it wins over a code of the same letters,\n"
    "so write such a code with a count: a1), else a code or animation text ('0:a 10:b').\n"
    "\n"
    "  --format F     gltf (FILE.gltf with FILE.bin beside it), glb (one binary file) or bvh\n"
    "  --spell WORD   the animation that 'spell WORD' prints, spelled the same way\n"
    "  --category C   every entry of category C, one glTF animation each (not for bvh)\n"
    "  -o FILE        the file to write\n"
    "  --left         a left hand (mirror image; codes are unchanged)\n"
    "  --db FILE      the library of SOURCE names, categories and letter shapes\n"
    "  --lps N        letters per second with --spell, 0.25 to 10 (default 2)\n"
    "  --fps N        frames per second of baked keys and BVH frames (default: the\n"
    "                 animation's own); with --spell also the spelled animation's rate\n"
    "\n"
    "A pose is the skeleton's pose; an animation is a glTF animation with linear keys\n"
    "(stepped ones with step keys; flat and smooth ones baked at the frame rate), or the BVH\n"
    "motion at the frame rate, rotations in Z X Y order. Units: metres in glTF, millimetres\n"
    "in BVH.\n"
    "\n"
    "Exit status: 0 ok, 1 when FILE cannot be written, 2 for a bad source or option.\n";

namespace {

// The clip of an entry: its code or animation in the entry's own profile.
Result<interop::Clip> entryClip(const db::Entry& entry, const AslResolver& resolver) {
    const Profile* profile = builtinProfile(entry.profile);
    if (!profile)
        return Error{"entry '" + entry.name + "' has an unknown profile '" + entry.profile + "'"};
    MotionOptions options;
    options.resolver = &resolver;
    options.ignoreWhitespace = false; // stored text: a code is one token
    auto motion = parseMotion(entry.code, options);
    if (!motion)
        return Error{"entry '" + entry.name + "': " + motion.error().message, 0,
                     motion.error().column};
    return interop::Clip{entry.name, std::move(motion).value(), *profile};
}

// The library of --db (an error), or the user's (a warning and none when it cannot be read).
Result<std::unique_ptr<db::Library>> library(const Args& args, bool needed) {
    auto opened = db::openLibrary(args.get("db"));
    if (opened || args.has("db") || needed)
        return opened;
    std::fprintf(stderr, "handcode-cli: %s (using the built-in shapes)\n",
                 opened.error().describe().c_str());
    return std::unique_ptr<db::Library>();
}

} // namespace

int runExport(const Invocation& inv) {
    const Args& args = inv.args;
    const std::optional<std::string> formatName = args.get("format");
    if (!formatName)
        return inv.usageError("--format gltf, glb or bvh is required");
    const std::optional<interop::Format> format = interop::formatFromName(*formatName);
    if (!format)
        return inv.usageError("unknown format '" + *formatName + "' (gltf, glb or bvh)");
    if (!args.has("output"))
        return inv.usageError("-o FILE is required");
    const int sources =
        int(args.positional.size()) + int(args.has("spell")) + int(args.has("category"));
    if (sources != 1)
        return inv.usageError("give exactly one of SOURCE, --spell WORD and --category C");
    if (args.has("lps") && !args.has("spell"))
        return inv.usageError("--lps only applies to --spell");

    interop::ExportInput input;
    if (args.has("left"))
        input.model.setHandedness(Handedness::Left);
    if (auto fps = args.get("fps")) {
        const std::optional<double> value = parseNumber(*fps);
        if (!value || !(*value > 0) || *value > kMaxFps)
            return inv.usageError("--fps expects a number above 0 and at most 1000, not '" + *fps +
                                  "'");
        input.fps = *value;
    }

    if (auto word = args.get("spell")) {
        SpellOptions options;
        if (const std::optional<int> failed = readSpellOptions(inv, options))
            return *failed;
        auto spelling = spellWord(args, *word, options);
        if (!spelling)
            return inv.fail(spelling.error(), kExitBadInput);
        input.clips.push_back({*word, Motion(std::move(spelling->animation)), paperProfile()});
    } else if (auto name = args.get("category")) {
        if (*format == interop::Format::Bvh)
            return inv.fail(interop::kBvhHoldsOneClip);
        const std::optional<db::Category> category = db::categoryFromName(*name);
        if (!category)
            return inv.usageError("unknown category '" + *name + "' (" + db::categoryList() + ")");
        auto lib = library(args, true);
        if (!lib)
            return inv.fail(lib.error(), kExitBadInput);
        auto entries = (*lib)->list(category);
        if (!entries)
            return inv.fail(entries.error(), kExitFailure);
        if (entries->empty())
            return inv.fail("the library has no entries of category '" + *name + "'");
        const AslResolver resolver = (*lib)->resolver();
        for (const db::Entry& e : *entries) {
            auto clip = entryClip(e, resolver);
            if (!clip)
                return inv.fail(clip.error(), kExitBadInput);
            input.clips.push_back(std::move(clip).value());
        }
    } else {
        const std::string& source = args.positional[0];
        auto lib = library(args, false);
        if (!lib)
            return inv.fail(lib.error(), kExitBadInput);
        AslResolver resolver = *lib ? (*lib)->resolver() : builtinAslResolver();
        auto found = *lib ? (*lib)->find(source) : Result<std::optional<db::Entry>>(std::nullopt);
        if (!found)
            return inv.fail(found.error(), kExitFailure);
        if (*found) {
            auto clip = entryClip(**found, resolver);
            if (!clip)
                return inv.fail(clip.error(), kExitBadInput);
            input.clips.push_back(std::move(clip).value());
        } else {
            MotionOptions options;
            options.resolver = &resolver;
            auto motion = parseMotion(source, options);
            if (!motion) {
                Error e = motion.error();
                e.line = e.line ? e.line : 1; // an argument is line 1 (docs/spec.md §4.2)
                return inv.fail(e, kExitBadInput);
            }
            // The animation's name in the file: a one-line source itself.
            const bool oneLine = source.find('\n') == std::string::npos && source.size() <= 60;
            input.clips.push_back({oneLine ? source : std::string("animation"),
                                   std::move(motion).value(), paperProfile()});
        }
    }

    if (Status s = interop::checkExport(input, *format); !s)
        return inv.fail(s.error().message);
    interop::ExportReport report;
    const std::string path = *args.get("output");
    if (Status s = interop::writeExport(input, *format, path, &report); !s)
        return inv.fail(s.error().message, kExitFailure);
    if (verbose())
        std::fprintf(stderr,
                     "handcode-cli export: %s: %zu vertices, %d animations, %d channels, %zu "
                     "keys, %zu BVH frames, largest weight-sum error %.2g\n",
                     path.c_str(), report.vertices, report.animations, report.channels, report.keys,
                     report.frames, report.maxWeightSumError);
    return kExitOk;
}

} // namespace hc::cli
