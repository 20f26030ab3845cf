// Users' mesh parts (OBJ, STL, 3DS) attached to a joint of the mesh body model: each format is read,
// posed with its joint and replaces the generated part there; unreadable files are refused with a
// message naming the file.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vtkRenderer.h>

#include "UiTestSupport.h"
#include "core/Error.h"
#include "io/DemoGaits.h"
#include "support/TestData.h"
#include "ui/scene/Scene.h"
#include "ui/scene/SceneAccess.h"

using namespace kinema;

namespace {

// The eight corners and twelve triangles of a cube of half-size `h` centred on the origin.
struct Cube {
    std::vector<glm::vec3> corners;
    std::vector<std::array<int, 3>> triangles;
    explicit Cube(float h) {
        for (int i = 0; i < 8; ++i) corners.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
        const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
        for (const auto& q : quads) {
            triangles.push_back({q[0], q[1], q[2]});
            triangles.push_back({q[0], q[2], q[3]});
        }
    }
};

void writeObj(const std::filesystem::path& file, const Cube& cube) {
    std::ofstream out(file);
    for (const auto& c : cube.corners) out << "v " << c.x << ' ' << c.y << ' ' << c.z << '\n';
    for (const auto& t : cube.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

void writeStl(const std::filesystem::path& file, const Cube& cube) {
    std::ofstream out(file);
    out << "solid cube\n";
    for (const auto& t : cube.triangles) {
        out << " facet normal 0 0 0\n  outer loop\n";
        for (int k : t) out << "   vertex " << cube.corners[k].x << ' ' << cube.corners[k].y << ' ' << cube.corners[k].z << '\n';
        out << "  endloop\n endfacet\n";
    }
    out << "endsolid cube\n";
}

// A minimal 3DS file: main chunk > editor > named object > triangle mesh > vertex and face lists.
void write3ds(const std::filesystem::path& file, const Cube& cube) {
    auto u16 = [](std::vector<char>& b, std::uint16_t v) { b.insert(b.end(), {char(v & 0xFF), char(v >> 8)}); };
    auto u32 = [](std::vector<char>& b, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) b.push_back(char((v >> (8 * i)) & 0xFF));
    };
    auto chunk = [&](std::uint16_t id, const std::vector<char>& body) {
        std::vector<char> b;
        u16(b, id);
        u32(b, static_cast<std::uint32_t>(body.size() + 6));
        b.insert(b.end(), body.begin(), body.end());
        return b;
    };
    std::vector<char> vertices;
    u16(vertices, static_cast<std::uint16_t>(cube.corners.size()));
    for (const auto& c : cube.corners)
        for (float v : {c.x, c.y, c.z}) {
            std::uint32_t bits;
            std::memcpy(&bits, &v, 4);
            u32(vertices, bits);
        }
    std::vector<char> faces;
    u16(faces, static_cast<std::uint16_t>(cube.triangles.size()));
    for (const auto& t : cube.triangles) {
        for (int k : t) u16(faces, static_cast<std::uint16_t>(k));
        u16(faces, 0);  // edge flags
    }
    std::vector<char> mesh = chunk(0x4110, vertices);
    const std::vector<char> faceChunk = chunk(0x4120, faces);
    mesh.insert(mesh.end(), faceChunk.begin(), faceChunk.end());
    std::vector<char> object = {'c', 'u', 'b', 'e', '\0'};
    const std::vector<char> trimesh = chunk(0x4100, mesh);
    object.insert(object.end(), trimesh.begin(), trimesh.end());
    const std::vector<char> data = chunk(0x4D4D, chunk(0x3D3D, chunk(0x4000, object)));
    std::ofstream(file, std::ios::binary).write(data.data(), static_cast<std::streamsize>(data.size()));
}

struct Figure {
    io::BvhDocument bvh = io::bakeDemoGait("normal", 1, 60.0);
    core::PoseCache poses{bvh.skeleton, bvh.motion};
    ui::Scene scene;
    int head = bvh.skeleton.find("Head");
    Figure() {
        scene.setSkeleton(bvh.skeleton, poses);
        scene.setBodyModel(ui::BodyModel::Mesh);
        scene.showFrame(0);
        scene.renderOffscreen(320, 240);
    }
    double top() {
        double b[6];
        ui::detail::SceneAccess::renderer(scene)->ComputeVisiblePropBounds(b);
        return b[3];
    }
    double headY() const { return poses.position(0, head).y; }
};

class GlSceneMeshPartTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GlSceneMeshPartTest, APartIsReadAndPosedWithItsJoint) {
    Figure f;
    ASSERT_GE(f.head, 0);
    const double height = 168.6;  // the demo skeleton's rest height in its units (cm)
    const double before = f.top();
    ASSERT_LT(before, f.headY() + 0.2 * height) << "the generated head part is smaller than the cube";
    const float half = static_cast<float>(0.1 * height);  // 34 cm across, near the head segment's 18 cm: not rescaled
    const auto file = test::scratchDir("ui-mesh-parts-" + GetParam().substr(1)) / ("cube" + GetParam());
    const Cube cube(half);
    if (GetParam() == ".obj") writeObj(file, cube);
    if (GetParam() == ".stl") writeStl(file, cube);
    if (GetParam() == ".3ds") write3ds(file, cube);
    f.scene.loadMeshPart(f.head, file.string());
    f.scene.renderOffscreen(320, 240).save(QString::fromStdString(file.string() + ".png"));
    // Centred on the head joint whatever its rotation: the cube reaches at least `half` above it.
    EXPECT_GT(f.top(), f.headY() + half - 1e-3);
    EXPECT_LT(f.top(), f.headY() + half * std::sqrt(3.0) + 1e-3);
}

TEST(GlSceneMeshPartReplace, AUsersPartHidesTheGeneratedPartOfItsJoint) {
    Figure f;
    const double before = f.top();  // the generated head part reaches highest
    const auto dir = test::scratchDir("ui-mesh-parts-replace");
    const auto file = dir / "tiny.obj";
    writeObj(file, Cube(3.0f));  // 6 cm across on an 18 cm head segment: small, not rescaled
    f.scene.loadMeshPart(f.head, file.string());
    const QImage image = f.scene.renderOffscreen(320, 240);
    image.save(QString::fromStdString((dir / "tiny-head.png").string()));
    EXPECT_LT(f.top(), before - 5.0) << "the generated head is still drawn";
    EXPECT_GT(f.top(), f.headY());
}

// "Gl" first: the test name must start with Gl to run in the OpenGL group (tests/CMakeLists.txt).
INSTANTIATE_TEST_SUITE_P(GlFormats, GlSceneMeshPartTest, ::testing::Values(".obj", ".stl", ".3ds"),
                         [](const auto& info) { return info.param.substr(1); });

TEST(GlSceneMeshPartErrors, UnreadablePartsAreRefusedWithTheFileName) {
    Figure f;
    const auto dir = test::scratchDir("ui-mesh-parts-bad");
    const std::string missing = (dir / "missing.obj").string();
    try {
        f.scene.loadMeshPart(f.head, missing);
        FAIL() << "a missing file was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    }
    const auto ply = dir / "part.ply";
    std::ofstream(ply) << "ply\n";
    EXPECT_THROW(f.scene.loadMeshPart(f.head, ply.string()), Error);
    const auto empty = dir / "empty.obj";
    std::ofstream(empty) << "# nothing\n";
    try {
        f.scene.loadMeshPart(f.head, empty.string());
        FAIL() << "an empty file was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no geometry"), std::string::npos) << e.what();
    }
    f.scene.renderOffscreen(320, 240);  // the figure still renders after the refusals
}

}  // namespace
