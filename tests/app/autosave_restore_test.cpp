// The question at start-up about work an earlier run left in its autosave file (a crash),
// answered in the real QMessageBox under Xvfb: Yes restores the pose, bookmarks and keys, No
// discards them, and a file that cannot be read is said so, kept aside, and crashes nothing.
#include "gui_fixture.h"
#include "modal_driver.h"

#include "authoringui.h"
#include "mainwindow.h"

#include "animation_text.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

namespace hc {
namespace {

using test::ModalDriver;

using test::poseOf;

// What an earlier run was working on: a pose, two bookmarks and keys at 15 fps, linear.
AuthoringState leftWork() {
    AuthoringState s;
    s.pose = poseOf("a4b3c3DhLm4n9o6pq5r9s6T");
    s.bookmarks = {{QStringLiteral("a4b3"), true}, {QStringLiteral("0B0"), false}};
    auto a = parseAnimation("# fps=15 interpolation=linear\n0:a4 10:b4\n");
    EXPECT_TRUE(a);
    s.animation = a ? *a : Animation{};
    s.frame = 10;
    return s;
}

class AutosaveRestore : public test::WindowTest {
protected:
    void SetUp() override {
        WindowTest::SetUp();
        if (!windowOpen())
            return;
        m_path = ui()->autosave()->path();
        QFile::remove(m_path + QStringLiteral(".unreadable"));
    }
    void TearDown() override {
        m_window.reset(); // a clean exit removes the autosave file
        if (!m_path.isEmpty())
            QFile::remove(m_path + QStringLiteral(".unreadable"));
    }
    AnimationAuthoring* authoring() const { return ui()->authoring(); }
    // The file a crashed run would have left.
    void leave(const QByteArray& bytes) {
        QDir().mkpath(QFileInfo(m_path).absolutePath());
        QFile f(m_path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly)) << m_path.toStdString();
        f.write(bytes);
    }

    QString m_path;
};

TEST_F(AutosaveRestore, YesRestoresThePoseTheBookmarksAndTheKeys) {
    const AuthoringState work = leftWork();
    leave(formatAuthoringState(work).toUtf8());
    ModalDriver driver({ModalDriver::press(QMessageBox::Yes)});
    ui()->offerRestore();
    ASSERT_EQ(driver.seen().size(), 1u);
    EXPECT_EQ(driver.seen()[0].title, QStringLiteral("Restore unsaved work?"));
    EXPECT_EQ(m_window->session()->pose(), work.pose);
    EXPECT_EQ(authoring()->bookmarks()->items(), work.bookmarks);
    EXPECT_EQ(authoring()->animation(), work.animation);
    EXPECT_EQ(authoring()->animation().fps(), 15);
    EXPECT_EQ(authoring()->currentFrame(), 10);
}

TEST_F(AutosaveRestore, NoDiscardsTheFile) {
    leave(formatAuthoringState(leftWork()).toUtf8());
    ModalDriver driver({ModalDriver::press(QMessageBox::No)});
    ui()->offerRestore();
    ASSERT_EQ(driver.seen().size(), 1u);
    EXPECT_EQ(m_window->session()->pose(), neutralPose());
    EXPECT_EQ(authoring()->bookmarks()->count(), 0);
    EXPECT_TRUE(authoring()->animation().empty());
    EXPECT_FALSE(QFileInfo::exists(m_path));
    // and the next start asks nothing
    ModalDriver again({});
    ui()->offerRestore();
    EXPECT_TRUE(again.seen().empty());
}

TEST_F(AutosaveRestore, NoLeftoverAsksNothing) {
    QFile::remove(m_path);
    ModalDriver driver({});
    ui()->offerRestore();
    EXPECT_TRUE(driver.seen().empty());
}

TEST_F(AutosaveRestore, AnUnreadableFileIsSaidSoKeptAsideAndRestoresNothing) {
    const QByteArray cases[] = {
        QByteArray("\xff\xfe\x00garbage", 10),
        "# handcode-autosave 1\npose a4!\n",
        "# handcode-autosave 1\nbookmark 7 a4\n",
        "# handcode-autosave 1\nframe -3\n",
        "# handcode-autosave 1\nanimation\n0:a 0:b\n",
        "# handcode-autosave 2\n",
        "",
    };
    for (const QByteArray& bytes : cases) {
        leave(bytes);
        ModalDriver driver({ModalDriver::press(QMessageBox::Ok)});
        ui()->offerRestore();
        ASSERT_EQ(driver.seen().size(), 1u) << bytes.toStdString();
        EXPECT_EQ(driver.seen()[0].title, QStringLiteral("Autosave not restored"));
        EXPECT_TRUE(driver.seen()[0].text.contains(QStringLiteral("line")))
            << driver.seen()[0].text.toStdString();
        EXPECT_FALSE(QFileInfo::exists(m_path));
        QFile kept(m_path + QStringLiteral(".unreadable"));
        ASSERT_TRUE(kept.open(QIODevice::ReadOnly));
        EXPECT_EQ(kept.readAll(), bytes);
        EXPECT_EQ(m_window->session()->pose(), neutralPose());
        EXPECT_EQ(authoring()->bookmarks()->count(), 0);
        EXPECT_TRUE(authoring()->animation().empty());
    }
}

} // namespace
} // namespace hc
