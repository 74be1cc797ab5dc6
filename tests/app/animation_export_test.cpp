// File → Export animation… and Export library entry… as a user runs them (the real menu
// actions and Qt's file dialog, under Xvfb): the timeline's keys on the drawn hand's
// proportions go to a .glb, a pose to a .gltf, the selected library entry to a .bvh
// (docs/interop.md).
#include "gui_fixture.h"
#include "modal_driver.h"

#include "authoringui.h"
#include "librarypanel.h"
#include "mainwindow.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenuBar>
#include <QTemporaryDir>
#include <QtEndian>

#include <cmath>

namespace hc {
namespace {

using test::ModalDriver;
using test::poseOf;

// The File menu's action of that text (ampersands ignored).
QAction* fileAction(MainWindow& window, const QString& text) {
    for (QAction* menu : window.menuBar()->actions())
        if (menu->menu() && menu->text().remove(QLatin1Char('&')) == QStringLiteral("File"))
            for (QAction* a : menu->menu()->actions())
                if (a->text().remove(QLatin1Char('&')) == text)
                    return a;
    return nullptr;
}

// The JSON chunk of a .glb (after the 12-byte header and the chunk's 8-byte header).
QJsonObject glbJson(const QByteArray& glb) {
    if (glb.size() < 20 || !glb.startsWith("glTF"))
        return {};
    const quint32 length = qFromLittleEndian<quint32>(glb.constData() + 12);
    return QJsonDocument::fromJson(glb.mid(20, qsizetype(length))).object();
}

class AnimationExportTest : public test::WindowTest {};

TEST_F(AnimationExportTest, ExportsTheTimelineOnTheDrawnHand) {
    // given two keys on the timeline and a hand 1.2 times the standard size
    AnimationAuthoring* authoring = m_window->authoringUi()->authoring();
    ASSERT_TRUE(authoring->setKey(0, poseOf("a4b3")));
    ASSERT_TRUE(authoring->setKey(24, poseOf("Ah2PT3u2")));
    HandProportions big;
    big.overall = 1.2;
    m_window->setProportions(big, false);
    QAction* action = fileAction(*m_window, QStringLiteral("Export animation..."));
    ASSERT_TRUE(action);

    // when the user exports it through the file dialog, naming the file without a suffix
    const QString path = file("timeline");
    ModalDriver driver({ModalDriver::chooseFile(path)});
    action->trigger();
    EXPECT_EQ(driver.pending(), 0u);
    EXPECT_EQ(driver.unexpected(), 0);

    // then the default filter's .glb holds the skinned hand, its 26 joints and one animation
    QFile f(path + QStringLiteral(".glb"));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly)) << "no " << f.fileName().toStdString();
    const QJsonObject gltf = glbJson(f.readAll());
    const QJsonArray nodes = gltf[QStringLiteral("nodes")].toArray();
    ASSERT_EQ(nodes.size(), kJointCount + 1);
    const QJsonObject wrist = nodes[idx(JointId::Wrist)].toObject();
    EXPECT_EQ(wrist[QStringLiteral("name")].toString(), QStringLiteral("wrist"));
    // the forearm (the bone ending at the wrist) is 1.2 times the standard one, in metres
    const double forearm = HandModel::standard().boneLength(idx(JointId::Wrist)) * 0.001;
    EXPECT_NEAR(wrist[QStringLiteral("translation")].toArray()[1].toDouble(), 1.2 * forearm, 1e-6);
    EXPECT_EQ(gltf[QStringLiteral("skins")].toArray().size(), 1);
    const QJsonArray animations = gltf[QStringLiteral("animations")].toArray();
    ASSERT_EQ(animations.size(), 1);
    EXPECT_EQ(animations[0].toObject()[QStringLiteral("name")].toString(),
              QStringLiteral("timeline"));
}

TEST_F(AnimationExportTest, WithoutKeysOrAnAnimationExportsThePose) {
    // given a pose and an empty timeline
    m_window->session()->changePose(poseOf("a4b3c3DhLm4n9o6pq5r9s6T"), QStringLiteral("victory"));
    const QString path = file("victory.gltf");
    ModalDriver driver({ModalDriver::chooseFile(path)});
    fileAction(*m_window, QStringLiteral("Export animation..."))->trigger();
    EXPECT_EQ(driver.unexpected(), 0);

    // then the .gltf (by its extension) and its .bin hold the posed skeleton, no animation
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QJsonObject gltf = QJsonDocument::fromJson(f.readAll()).object();
    EXPECT_TRUE(QFile::exists(file("victory.bin")));
    EXPECT_FALSE(gltf.contains(QStringLiteral("animations")));
    // n9 bends the ring PIP 90° (from a rest rotation of none): w = cos 45°
    const QJsonArray q = gltf[QStringLiteral("nodes")]
                             .toArray()[idx(JointId::RingPip)]
                             .toObject()[QStringLiteral("rotation")]
                             .toArray();
    ASSERT_EQ(q.size(), 4);
    EXPECT_NEAR(q[3].toDouble(), std::cos(glm::radians(45.0)), 1e-4);
}

TEST_F(AnimationExportTest, ExportsTheSelectedEntryAsBvh) {
    // given the shipped "Wave Hello" gesture selected in the library
    ASSERT_TRUE(m_window->libraryPanel()->selectEntry(QStringLiteral("Wave Hello")));
    QAction* action = fileAction(*m_window, QStringLiteral("Export library entry..."));
    ASSERT_TRUE(action);

    // when it is exported to a file named .bvh (the extension wins over the filter)
    const QString path = file("wave.bvh");
    ModalDriver driver({ModalDriver::chooseFile(path)});
    action->trigger();
    EXPECT_EQ(driver.unexpected(), 0);

    // then the file is BVH with one frame per frame of the entry at its rate, and frame 0 keeps
    // the forearm its length below the wrist
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(f.readAll());
    EXPECT_TRUE(text.startsWith(QStringLiteral("HIERARCHY\nROOT forearm\n")));
    const auto entry = m_window->libraryPanel()->currentEntry();
    ASSERT_TRUE(entry);
    auto motion = parseMotion(entry->code, {&m_window->session()->resolver(), false});
    ASSERT_TRUE(motion && motion->isAnimation());
    const int frames =
        int(std::ceil(motion->animation().duration() * motion->animation().fps() - 1e-9)) + 1;
    EXPECT_TRUE(text.contains(QStringLiteral("\nFrames: %1\n").arg(frames))) << frames;
    const double forearm = HandModel::standard().boneLength(idx(JointId::Wrist));
    EXPECT_TRUE(text.contains(QStringLiteral("\n0.000000 %1 0.000000 ").arg(-forearm, 0, 'f', 6)));
}

} // namespace
} // namespace hc
