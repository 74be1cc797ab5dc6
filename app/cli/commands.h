#pragma once
// The subcommands of handcode-cli (SPEC §4.2). Each returns the process exit status.

namespace hc::cli {

int runCompact(int argc, char** argv);  // compact [CODE...]
int runVector(int argc, char** argv);   // vector CODE
int runPose(int argc, char** argv);     // pose CODE
int runRender(int argc, char** argv);   // render CODE -o FILE.png
int runSheet(int argc, char** argv);    // sheet ... -o FILE.png
int runLibrary(int argc, char** argv);  // library list|show|search|import|export|check
int runSpell(int argc, char** argv);    // spell WORD [--lps N]
int runLesson(int argc, char** argv);   // lesson run FILE | list [DIR]

} // namespace hc::cli
