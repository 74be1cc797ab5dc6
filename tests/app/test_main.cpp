// The main() of app_tests. Qt 3D 6.4 cannot be shut down safely, so its windows are never
// deleted (app/view/handview.h): the process ends like the app does, with endProcess() once
// every test has run and reported, without the teardown of Qt 3D or of the application.
#include "handview.h"

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    const int status = RUN_ALL_TESTS();
    hc::endProcess(status);
}
