#pragma once
// The commands of handcode-cli (docs/spec.md §4.2): their --help texts and run functions. The table
// that ties them together, with each command's options and operand counts, is kCommands[] in
// app/cli/main.cpp; a run function only sees arguments that passed its row.

#include "dispatch.h"

namespace hc::cli {

extern const char kCompactUsage[];
extern const char kVectorUsage[];
extern const char kPoseUsage[];
extern const char kRenderUsage[];
extern const char kSheetUsage[];
extern const char kSpellUsage[];
extern const char kExportUsage[];

int runCompact(const Invocation& inv); // compact [CODE...]
int runVector(const Invocation& inv);  // vector CODE
int runPose(const Invocation& inv);    // pose CODE
int runRender(const Invocation& inv);  // render CODE -o FILE.png
int runSheet(const Invocation& inv);   // sheet ... -o FILE.png
int runSpell(const Invocation& inv);   // spell WORD [--lps N]
int runExport(const Invocation& inv);  // export --format F SOURCE -o FILE (cli_export.cpp)

// library ACTION: app/cli/cli_library.cpp
extern const char kLibraryUsage[]; ///< what follows the generated action list
extern const char kLibraryListUsage[];
extern const char kLibraryShowUsage[];
extern const char kLibrarySearchUsage[];
extern const char kLibraryImportUsage[];
extern const char kLibraryExportUsage[];
extern const char kLibraryCheckUsage[];
extern const char kLibraryDeleteUsage[];
extern const char kLibraryRenameUsage[];

int runLibraryList(const Invocation& inv);
int runLibraryShow(const Invocation& inv);
int runLibrarySearch(const Invocation& inv);
int runLibraryImport(const Invocation& inv);
int runLibraryExport(const Invocation& inv);
int runLibraryCheck(const Invocation& inv);
int runLibraryDelete(const Invocation& inv);
int runLibraryRename(const Invocation& inv);

// lesson ACTION: app/cli/cli_lesson.cpp
extern const char kLessonUsage[]; ///< what follows the generated action list
extern const char kLessonRunUsage[];
extern const char kLessonListUsage[];

int runLessonRun(const Invocation& inv);  // lesson run FILE [--answers ...]
int runLessonList(const Invocation& inv); // lesson list [DIR]
// lesson pack|install: app/cli/cli_lessonpack.cpp
extern const char kLessonPackUsage[];
extern const char kLessonInstallUsage[];
int runLessonPack(const Invocation& inv);    // lesson pack FILE... -o PACK
int runLessonInstall(const Invocation& inv); // lesson install PACK [--replace]

} // namespace hc::cli
