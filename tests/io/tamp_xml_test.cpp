// The TAMP benchmark's XML format (io/tamp_xml.hpp): the two bundled problems imported, their
// defects reported with their lines, and errors of malformed files with file:line.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "geometry/world.hpp"
#include "io/generate.hpp"
#include "io/links_loader.hpp"
#include "io/tamp_xml.hpp"
#include "io/world_loader.hpp"
#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using asymov::InputError;
using asymov::io::TampDiagnostic;
using asymov::io::TampImport;
using asymov::io::TampImportOptions;
using asymov::testing::TempDir;

const std::string kSource = ASYMOV_SOURCE_DIR;
const fs::path kBench = kSource + "/examples/tamp-benchmark";
const fs::path kHanoi = kBench / "problem1/hanoi_xml/hanoi3.xml";
const fs::path kBlocks = kBench / "problem2/blocksworld_xml/blocksworldC.xml";
const fs::path kUrdf = kSource + "/examples/robots/pr2_description/urdf/pr2_simplified.urdf";
const fs::path kTemplate = kSource + "/examples/robots/pr2-world.yaml";

TampImportOptions options() {
  TampImportOptions o;
  o.robotUrdf = kUrdf;
  o.robotTemplate = kTemplate;
  return o;
}

// The diagnostic at `line` whose message contains `text`, or nullptr.
const TampDiagnostic* find(const TampImport& in, int line, const std::string& text) {
  for (const auto& d : in.diagnostics)
    if (d.line == line && d.message.find(text) != std::string::npos) return &d;
  return nullptr;
}

std::string all(const TampImport& in) {
  std::string out;
  for (const auto& d : in.diagnostics) out += d.str() + "\n";
  return out;
}

// The InputError of reading `text` as a problem file in `dir`.
std::string readError(const TempDir& dir, const std::string& text) {
  const fs::path file = dir.write("p_xml/problem.xml", text);
  try {
    asymov::io::readTampXml(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* kBox = "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";

std::string object(const std::string& name, const std::string& pose, const std::string& geom = "box.obj") {
  return "<obj><name>" + name + "</name><geom>" + geom + "</geom>\n<pose>" + pose +
         "</pose>\n<moveable>true</moveable></obj>\n";
}

TEST(TampXml, ReadsHanoiAsWritten) {
  const auto p = asymov::io::readTampXml(kHanoi);
  ASSERT_EQ(p.objects.size(), 7u);
  int movable = 0;
  for (const auto& o : p.objects) movable += o.movable ? 1 : 0;
  EXPECT_EQ(movable, 3);
  const auto* disc1 = p.find("disc1");
  ASSERT_NE(disc1, nullptr);
  EXPECT_EQ(disc1->t, Eigen::Vector3d(0.75, 0.075, 0.232));
  EXPECT_EQ(disc1->mesh.filename(), "cylinder1.obj");
  EXPECT_EQ(disc1->mesh.parent_path().filename(), "hanoi_meshes");
  ASSERT_EQ(disc1->grasps.size(), 1u);
  EXPECT_TRUE(disc1->grasps[0].continuous);
  EXPECT_EQ(disc1->grasps[0].type, "side");
  EXPECT_EQ(disc1->grasps[0].axis, Eigen::Vector3d(0, 0, 1));
  EXPECT_DOUBLE_EQ(disc1->grasps[0].t.z(), 0.12);
  const auto* disc2 = p.find("disc2");
  ASSERT_EQ(disc2->supports.size(), 1u);
  EXPECT_TRUE(disc2->supports[0].point());
  EXPECT_DOUBLE_EQ(disc2->supports[0].zmin, 0.065);
  ASSERT_EQ(disc2->attachments.size(), 1u);
  EXPECT_EQ(disc2->attachments[0].first, "disc1");
  EXPECT_EQ(disc2->attachments[0].second, 46);
  const auto* table = p.find("table");
  ASSERT_EQ(table->supports.size(), 1u);
  EXPECT_FALSE(table->supports[0].point());
  EXPECT_DOUBLE_EQ(table->supports[0].xmin, -0.58);
  EXPECT_EQ(table->supports[0].line, 82);
  ASSERT_EQ(p.robots.size(), 1u);
  EXPECT_FALSE(p.robots[0].moveBase);
  EXPECT_DOUBLE_EQ(*p.robots[0].torso, 0.1);
  ASSERT_TRUE(p.robots[0].rightArm);
  EXPECT_DOUBLE_EQ((*p.robots[0].rightArm)[0], -0.5);
  EXPECT_DOUBLE_EQ(p.robots[0].baseT.z(), -0.67);
}

TEST(TampXml, ImportsHanoiIntoAWorldThatLoads) {
  TempDir dir;
  asymov::io::TampCheck check;
  const TampImport in = asymov::io::importAndWriteTampXml(kHanoi, dir.path(), options(), &check);
  auto world = asymov::io::loadWorld(dir.path() / "world.yaml");
  EXPECT_EQ(world->objectIds().size(), 3u);
  EXPECT_EQ(world->staticBodies().size(), 4u);
  EXPECT_EQ(world->surfaces().size(), 6u);  // table, three pegs, disc2, disc3
  const auto disc1 = *world->findRobot("disc1");
  EXPECT_EQ(world->grasps(disc1).size(), 16u);  // 8 angles, two grippers
  EXPECT_EQ(world->placements(disc1).size(), 1u);
  // The file's template is the gripper 0.12 above the disc's origin; asymov's grasp is the disc
  // in the gripper frame: 0.12 below.
  EXPECT_NEAR(world->grasps(disc1)[0].frameToObject.translation().z(), -0.12, 1e-9);
  // disc1 on disc2 (the file's attachment) and disc3 on peg1 (not listed, found by the poses).
  EXPECT_EQ(world->initialSupport(disc1), world->findRobot("disc2"));
  std::vector<std::pair<std::string, std::string>> rests(in.restsOn.begin(), in.restsOn.end());
  EXPECT_NE(std::find(rests.begin(), rests.end(), std::make_pair(std::string("disc3"), std::string("peg1/sssp-0"))),
            rests.end());
  EXPECT_NE(find(in, 50, "starts on 'peg1/sssp-0'"), nullptr) << all(in);
  // The table's support is 1.5 cm above its mesh: reported at the <sssp> line, kept.
  EXPECT_NE(find(in, 82, "tops out at 0.7653"), nullptr) << all(in);
  // The cups: their hulls overlap over each other's handles, their meshes do not.
  EXPECT_NE(find(in, 0, "the convex hulls of disc1, disc2, disc3, peg1 collide in the initial state where their meshes "
                       "do not: rule 'mesh-model'"),
            nullptr)
      << all(in);
  EXPECT_TRUE(check.collisions.empty()) << check.collisions.front();
  // The base does not move; the robot starts where the file says.
  const auto pr2 = *world->findRobot("pr2");
  EXPECT_EQ(world->robot(pr2).name(), "pr2");
  EXPECT_NE(in.worldYaml.find("moves: torso-arms"), std::string::npos);
  EXPECT_NE(in.worldYaml.find("r_shoulder_pan_joint: -0.5"), std::string::npos);
  EXPECT_NE(in.worldYaml.find("base: {xyz: [0, 0, -0.67]}"), std::string::npos);
}

TEST(TampXml, ReportsTheDefectsOfBlocksworldC) {
  TempDir dir;
  TampImportOptions o = options();
  o.pddlProblem = kBench / "problem2/blocksworld_pb_C.pddl";
  const TampImport in = asymov::io::importTampXml(kBlocks, dir.path(), o);
  // The top grasp templates: read as the format says (3 x 4, row by row) they are rotations,
  // and top grasps (the gripper's x axis, its way in, down): no rule applies to them.
  for (int line : {35, 58, 81}) EXPECT_EQ(find(in, line, "template"), nullptr) << line << "\n" << all(in);
  // The base 0.7 m below the table's legs, at the <basepose> line.
  EXPECT_NE(find(in, 124, "0.730 m below the lowest point of the static bodies"), nullptr) << all(in);
  // Names that differ from the PDDL's, at each <name> line; the undeclared d of its :init.
  EXPECT_NE(find(in, 29, "'block_a' is 'a' in blocksworld_pb_C.pddl"), nullptr) << all(in);
  EXPECT_NE(find(in, 5, "'blue_tray' is 'blue-tray'"), nullptr) << all(in);
  EXPECT_NE(find(in, 8, "names 'd', which :objects does not declare"), nullptr) << all(in);
  // block_a stands 5 mm below the table's support: settled onto it, printed.
  EXPECT_NE(find(in, 31, "rule 'settle'"), nullptr) << all(in);
  asymov::io::writeTampImport(in, dir.path());
  auto world = asymov::io::loadWorld(dir.path() / "world.yaml");
  const auto& grasp = world->grasps(*world->findRobot("block_a"))[0];
  EXPECT_TRUE(grasp.frameToObject.inverse().linear().col(0).isApprox(Eigen::Vector3d(0, 0, -1), 1e-9));
  EXPECT_NEAR(grasp.frameToObject.inverse().translation().z(), 0.06, 1e-9);
}

TEST(TampXml, AGraspTemplateThatIsNoRotationIsRepairedByItsType) {
  TempDir dir;
  dir.write("p_meshes/box.obj", kBox);
  // The first nine numbers of blocksworld C's template read as a 3 x 3 block: three equal rows.
  const std::string obj = "<obj><name>a</name><geom>box.obj</geom><pose>1 0 0 0 0 1 0 0 0 0 1 0</pose>\n"
                          "<moveable>true</moveable><grasps>\n<gc type=\"top\">\n"
                          "<template>0 0 -1 0 0 0 -1 0 0 0 -1 0.06</template><axis>0 0 1</axis></gc>\n"
                          "<gc type=\"pinch\"><template>0 0 -1 0 0 0 -1 0 0 0 -1 0.06</template><axis>0 0 1</axis></gc>"
                          "</grasps></obj>\n";
  const fs::path file = dir.write("p_xml/p.xml", "<problem><objects>\n" + obj +
                                                     "</objects><robots><robot><name>pr2</name></robot></robots>"
                                                     "</problem>\n");
  TampImportOptions o = options();
  const TampImport in = asymov::io::importTampXml(file, dir.path() / "out", o);
  const auto* top = find(in, 5, "is not a rotation: rule 'grasp-by-type'");
  ASSERT_NE(top, nullptr) << all(in);
  EXPECT_EQ(top->kind, TampDiagnostic::Kind::kWarning);
  EXPECT_NE(find(in, 6, "is neither top nor side: rule 'drop'"), nullptr) << all(in);
  asymov::io::writeTampImport(in, dir.path() / "out");
  auto world = asymov::io::loadWorld(dir.path() / "out/world.yaml");
  const auto& grasps = world->grasps(*world->findRobot("a"));
  ASSERT_EQ(grasps.size(), 16u);  // the top family on both grippers; the pinch one dropped
  EXPECT_TRUE(grasps[0].frameToObject.inverse().linear().col(0).isApprox(Eigen::Vector3d(0, 0, -1), 1e-9));
}

// The imported worlds in examples/tamp-benchmark are what examples/tamp-benchmark/import.sh makes.
TEST(TampXml, BundledWorldsAreUpToDate) {
  TampImportOptions o = options();
  o.copyMeshes = false;
  o.moves = "torso-right_arm";  // as examples/tamp-benchmark/import.sh
  o.pddlProblem = kBench / "problem1/hanoi_pb_3.pddl";
  o.meshCollisionBodies = {"disc1", "disc2", "disc3", "peg1"};  // rule 'mesh-model', as tested above
  EXPECT_EQ(asymov::io::importTampXml(kHanoi, kBench / "hanoi3", o).worldYaml,
            asymov::testing::readFile(kBench / "hanoi3/world.yaml"));
  o.pddlProblem = kBench / "problem2/blocksworld_pb_C.pddl";
  o.meshCollisionBodies.clear();
  o.moves = "torso-arms";
  o.baseHeight = asymov::io::TampBaseHeight::kFloor;
  EXPECT_EQ(asymov::io::importTampXml(kBlocks, kBench / "blocksworld-C", o).worldYaml,
            asymov::testing::readFile(kBench / "blocksworld-C/world.yaml"));
  auto world = asymov::io::loadWorld(kBench / "blocksworld-C/world.yaml");
  EXPECT_EQ(world->objectIds().size(), 3u);
  // Every placement lifts the object 0.1 m off its support (--lift); the robot moves its torso
  // and both arms (--moves torso-arms), not its base, head or fingers.
  for (auto id : world->objectIds())
    for (const auto& pl : world->placements(id)) EXPECT_DOUBLE_EQ(pl.lift, 0.1);
  const auto& pr2 = world->robot(*world->findRobot("pr2"));
  std::vector<bool> moving = world->movingVariables(*world->findRobot("pr2"));
  for (std::size_t v = 0; v < moving.size(); ++v) {
    const std::string& name = pr2.variables()[v].name;
    const bool arm =
        (name.rfind("r_", 0) == 0 || name.rfind("l_", 0) == 0) && name.find("gripper") == std::string::npos;
    EXPECT_EQ(moving[v], arm || name == "torso_lift_joint") << name;
  }
}

TEST(TampXml, MovesNamesAWrittenGroup) {
  TampImportOptions o = options();
  o.copyMeshes = false;
  o.moves = "both_arms";
  try {
    (void)asymov::io::importTampXml(kHanoi, kBench / "hanoi3", o);
    FAIL() << "expected an input error";
  } catch (const asymov::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--moves both_arms: no such group"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("right_arm"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hanoi3.xml"), std::string::npos) << e.what();
  }
}

TEST(TampXml, FixedGraspsStablePosesAndTheirChecks) {
  TempDir dir;
  dir.write("p_meshes/box.obj", kBox);
  // A fixed top grasp whose x axis is not down (a warning), a stable pose lying on its side 2 cm
  // up, one that is no rotation (dropped), and a support region on a static body.
  const std::string a = "<obj><name>a</name><geom>box.obj</geom><pose>1 0 0 0.5 0 1 0 0 0 0 1 0.3</pose>\n"
                        "<moveable>true</moveable><grasps>\n<gf type=\"top\">\n"
                        "<template>1 0 0 0 0 1 0 0 0 0 1 0.1</template></gf></grasps>\n"
                        "<sop><template>1 0 0 0 0 -1 0 1 0</template><axis>0 0 1</axis><distance>0.02</distance></sop>\n"
                        "<sop><template>1 1 1 0 0 0 0 0 0</template><axis>0 0 1</axis></sop></obj>\n";
  const std::string t = "<obj><name>t</name><geom>box.obj</geom><pose>1 0 0 0 0 1 0 0 0 0 1 0</pose>\n"
                        "<moveable>false</moveable><sssp><xmin>0</xmin><xmax>0.8</xmax><ymin>-0.2</ymin>"
                        "<ymax>0.2</ymax><zmin>0.3</zmin><zmax>0.3</zmax></sssp></obj>\n";
  const fs::path file = dir.write("p_xml/p.xml", "<problem><objects>\n" + a + t +
                                                     "</objects><robots><robot><name>pr2</name>"
                                                     "<movebase>true</movebase></robot></robots></problem>\n");
  const TampImport in = asymov::io::importTampXml(file, dir.path() / "out", options());
  EXPECT_NE(find(in, 5, "a top grasp whose gripper x axis (its way in) is [1, 0, 0]"), nullptr) << all(in);
  EXPECT_NE(find(in, 7, "is not a rotation: rule 'drop'"), nullptr) << all(in);
  EXPECT_NE(in.worldYaml.find("moves: base-torso-arms"), std::string::npos);
  asymov::io::writeTampImport(in, dir.path() / "out");
  auto world = asymov::io::loadWorld(dir.path() / "out/world.yaml");
  const auto object = *world->findRobot("a");
  ASSERT_EQ(world->grasps(object).size(), 2u);  // one fixed grasp per gripper
  EXPECT_NEAR(world->grasps(object)[0].frameToObject.translation().z(), -0.1, 1e-12);
  ASSERT_EQ(world->placements(object).size(), 1u);
  const auto& offset = world->placements(object)[0].offset;
  EXPECT_NEAR(offset.translation().z(), 0.021, 1e-12);  // distance + the 1 mm clearance
  EXPECT_TRUE(offset.linear().col(1).isApprox(Eigen::Vector3d(0, 0, 1), 1e-9));
  ASSERT_EQ(world->surfaces().size(), 1u);
  EXPECT_EQ(world->surfaces()[0].name, "t/sssp-0");
  EXPECT_TRUE(world->surfaces()[0].size.isApprox(Eigen::Vector2d(0.8, 0.4)));
  EXPECT_TRUE(world->surfaces()[0].pose.translation().isApprox(Eigen::Vector3d(0.4, 0, 0.3)));
}

TEST(TampXml, BaseHeightRuleFloorPutsTheBaseOnTheFloor) {
  TempDir dir;
  TampImportOptions o = options();
  o.baseHeight = asymov::io::TampBaseHeight::kFloor;
  const TampImport in = asymov::io::importTampXml(kBlocks, dir.path(), o);
  EXPECT_NE(find(in, 124, "rule 'floor'"), nullptr) << all(in);
  EXPECT_NE(in.worldYaml.find("base: {xyz: [0, 0, -0.94"), std::string::npos) << in.worldYaml;
}

TEST(TampXml, CanonicalGraspRotations) {
  const auto top = asymov::io::detail::canonicalGraspRotation("top", Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(top);
  EXPECT_TRUE(top->col(0).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(top->determinant(), 1.0, 1e-12);
  const auto side = asymov::io::detail::canonicalGraspRotation("side", Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(side);
  EXPECT_TRUE(side->isIdentity(1e-12));
  EXPECT_FALSE(asymov::io::detail::canonicalGraspRotation("pinch", Eigen::Vector3d::UnitZ()));
  auto bad = asymov::io::detail::checkRotation((Eigen::Matrix3d() << 0, 0, -1, 0, 0, -1, 0, 0, -1).finished());
  EXPECT_TRUE(bad.degenerate);
}

TEST(TampXml, MalformedFilesAreErrorsAtTheirLine) {
  TempDir dir;
  dir.write("p_meshes/box.obj", kBox);
  const std::string file = (dir.path() / "p_xml/problem.xml").string();
  EXPECT_EQ(readError(dir, "<problem>\n<objects>\n<obj>\n</problem>\n").rfind(file + ":3: error: not well-formed XML", 0),
            0u);
  const std::string ok = "1 0 0 0 0 1 0 0 0 0 1 0";
  EXPECT_EQ(readError(dir, "<problem><objects>\n" + object("a", ok) + "</objects></problem>\n"), "no error");
  EXPECT_EQ(readError(dir, "<problem><objects>\n" + object("a", "1 0 0 0 0 1 0 0 0 0 1") + "</objects></problem>\n"),
            file + ":3: error: object 'a' <pose> must be 12 numbers (a 3 x 4 matrix [R | t], row by row), got 11");
  EXPECT_EQ(readError(dir, "<problem><objects>\n" + object("a", "1 0 0 0 0 1 0 0 0 0 x 0") + "</objects></problem>\n"),
            file + ":3: error: object 'a' <pose>: 'x' is not a number");
  const std::string missing = readError(dir, "<problem><objects>\n" + object("a", ok, "none.obj") + "</objects></problem>\n");
  EXPECT_EQ(missing.rfind(file + ":2: error: mesh file 'none.obj' not found (looked in ", 0), 0u) << missing;
  EXPECT_NE(missing.find("p_meshes"), std::string::npos) << missing;
  const std::string attach = readError(dir, "<problem><objects>\n" + object("a", ok).insert(5, "<attachments>\n<name>zz</name></attachments>") +
                                                "</objects></problem>\n");
  EXPECT_EQ(attach, file + ":3: error: object 'a' lists 'zz' in its <attachments>, which is no object of the file");
  EXPECT_EQ(readError(dir, "<problem><robots>\n<robot><name>r</name>\n<left_arm>0.5 0 0</left_arm></robot></robots></problem>"),
            file + ":3: error: robot 'r' <left_arm> must be 7 numbers (the arm's 7 joint values, shoulder to wrist), got 3");
  EXPECT_EQ(readError(dir, "<problem><objects>\n" + object("a", ok).replace(object("a", ok).find("true"), 4, "yes") +
                               "</objects></problem>\n"),
            file + ":4: error: object 'a' <moveable> must be true or false, got 'yes'");
  EXPECT_EQ(readError(dir, "<problem><objects>\n" + object("a", ok) + object("a", ok) + "</objects></problem>\n"),
            file + ":5: error: two objects are named 'a' (the other at line 2)");
}

TEST(TampXml, NotARotationPoseIsAnErrorAndUnknownElementsAreWarnings) {
  TempDir dir;
  dir.write("p_meshes/box.obj", kBox);
  const fs::path file = dir.write("p_xml/problem.xml", "<problem><objects>\n" +
                                                           object("a", "0 0 -1 0 0 0 -1 0 0 0 -1 0.1") +
                                                           "</objects>\n<extra/></problem>\n");
  const auto p = asymov::io::readTampXml(file);
  ASSERT_EQ(p.diagnostics.size(), 1u);
  EXPECT_EQ(p.diagnostics[0].str(), file.string() + ":6: warning: unknown element <extra> in <problem>: ignored");
  TampImportOptions o = options();
  try {
    asymov::io::importTampXml(file, dir.path() / "out", o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ":3: error: object 'a' <pose> is not a rotation", 0), 0u)
        << e.what();
  }
}

TEST(TampXml, CommandWritesTheWorldAndReportsErrorsWithFileAndLine) {
  TempDir dir;
  auto run = asymov::testing::runAsymov({"import-tamp-xml", kHanoi.string(), "--robot", kUrdf.string(),
                                         "--robot-template", kTemplate.string(), "-o", (dir.path() / "h").string()});
  EXPECT_EQ(run.exitCode, 0) << run.output();
  EXPECT_NE(run.output().find("3 movable objects, 4 static bodies, 6 support surfaces, 6 grasps"), std::string::npos)
      << run.output();
  EXPECT_NE(run.output().find("initial state: no collision"), std::string::npos) << run.output();
  EXPECT_TRUE(fs::exists(dir.path() / "h/meshes/cylinder1.obj"));
  auto check = asymov::testing::runAsymov({"check", (dir.path() / "h/world.yaml").string()});
  EXPECT_EQ(check.exitCode, 0) << check.output();
  dir.write("b_meshes/box.obj", kBox);
  const fs::path bad = dir.write("b_xml/bad.xml", "<problem><objects>\n" + object("a", "1 0 0") + "</objects></problem>\n");
  auto err = asymov::testing::runAsymov({"import-tamp-xml", bad.string(), "--robot", kUrdf.string(), "-o",
                                         (dir.path() / "b").string()});
  EXPECT_EQ(err.exitCode, 3) << err.output();
  EXPECT_NE(err.output().find(bad.string() + ":3: error: object 'a' <pose> must be 12 numbers"), std::string::npos)
      << err.output();
}

}  // namespace

namespace {

// hanoi3's task side (examples/tamp-benchmark/hanoi3/meta.yaml): the PR2 moves its torso and
// right arm, and its `hands: [r_gripper]` gives its compositions every grasp of the right
// gripper and none of the left one, which the torso moves too; the domain has the rule of the
// smaller disc.
TEST(TampXml, Hanoi3TaskSideUsesTheMovingGripperOnly) {
  const asymov::io::LinkedProblem lp = asymov::io::loadLinkedProblem(kBench / "hanoi3/problem.links.yaml");
  ASSERT_EQ(lp.links.compositions.size(), 3u);
  for (const auto& c : lp.links.compositions) {
    EXPECT_EQ(c.graspNames.size(), 8u) << c.name;
    EXPECT_EQ(c.grasps.size(), 8u) << c.name;  // side-r-0 .. side-r-7
    for (int g : c.grasps) EXPECT_EQ(lp.world->grasps(c.objectId)[static_cast<std::size_t>(g)].frame, "r_gripper");
  }
  const std::string problem = asymov::testing::readFile(kBench / "hanoi3/problem.pddl");
  EXPECT_NE(problem.find("(may-rest-on disc1 disc2)"), std::string::npos);
  EXPECT_EQ(problem.find("(may-rest-on disc2 disc1)"), std::string::npos);
  EXPECT_EQ(problem.find("(may-rest-on disc3 disc2)"), std::string::npos);
}

}  // namespace

namespace {

// The files `asymov generate` writes from examples/tamp-benchmark/DIR/meta.yaml, checked to be
// the problem and links files committed there.
asymov::io::GeneratedProblem generatedAsCommitted(const fs::path& dir) {
  asymov::io::GeneratedProblem g = asymov::io::generateBasicProblem(dir / "meta.yaml");
  EXPECT_EQ(g.problem, asymov::testing::readFile(dir / "problem.pddl"));
  EXPECT_EQ(g.links, asymov::testing::readFile(dir / "problem.links.yaml"));
  return g;
}

// The task planner's plan for the generated files of examples/tamp-benchmark/DIR, checked by
// validate-plan; empty (and a failure) when there is none.
std::string validTaskPlan(const fs::path& dir) {
  asymov::testing::TempDir tmp;
  const fs::path planFile = tmp.path() / "plan.txt";
  const std::string domain = (dir / "domain.pddl").string(), problem = (dir / "problem.pddl").string();
  auto run = asymov::testing::runAsymov({"plan", domain, problem, "--plan-file", planFile.string()});
  EXPECT_EQ(run.exitCode, 0) << run.output();
  if (run.exitCode != 0) return "";
  auto check = asymov::testing::runAsymov({"validate-plan", domain, problem, planFile.string()});
  EXPECT_EQ(check.exitCode, 0) << check.output();
  return asymov::testing::readFile(planFile);
}

// Spots (a meta file's `spots`): a peg holds one disc directly. hanoi3's generated files are what
// its meta file writes; with them the task planner's plan is a real Hanoi solution, which needs
// the middle peg, and never puts a disc directly on a peg that holds one. Without spots a disc
// "aside" on the static world was any peg, and the symbolic plan put two discs on one peg.
TEST(Generate, SpotsHoldOneObjectAtATime) {
  const asymov::io::GeneratedProblem g = generatedAsCommitted(kBench / "hanoi3");
  EXPECT_EQ(g.domain, asymov::testing::readFile(kBench / "hanoi3/domain.pddl"));
  for (const char* fact : {"(at-spot disc3-start peg1)", "(at-spot disc3-goal peg3)", "(at-spot disc1-at-peg2 peg2)",
                           "(spot-free peg2)", "(spot-free peg3)"})
    EXPECT_NE(g.problem.find(fact), std::string::npos) << fact;
  EXPECT_EQ(g.problem.find("(spot-free peg1)"), std::string::npos);  // disc3 starts on it
  EXPECT_EQ(g.problem.find("disc3-at-peg3"), std::string::npos);     // the goal is that spot
  EXPECT_EQ(g.problem.find("disc1-aside"), std::string::npos);       // every surface is a spot

  const std::string text = validTaskPlan(kBench / "hanoi3");
  ASSERT_FALSE(text.empty());
  // Replay: which disc is directly on each peg.
  std::map<std::string, std::string> onPeg{{"peg1", "disc3"}};
  std::istringstream plan(text);
  bool middle = false;
  for (std::string line; std::getline(plan, line);) {
    std::istringstream words(line.substr(line.find('(') + 1));
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x.back() == ')' ? x.substr(0, x.size() - 1) : x);
    if (w.empty()) continue;
    if (w[0] == "place-at-spot") {
      EXPECT_EQ(onPeg.count(w[7]), 0u) << line << ": " << w[7] << " holds " << onPeg[w[7]];
      onPeg[w[7]] = w[2];
      middle = middle || w[7] == "peg2";
    }
    if (w[0] == "pick-at-spot") onPeg.erase(w[7]);
  }
  EXPECT_TRUE(middle);
  EXPECT_EQ(onPeg, (std::map<std::string, std::string>{{"peg3", "disc3"}}));

  // Errors, at their line.
  const std::string meta = asymov::testing::readFile(kBench / "hanoi3/meta.yaml");
  asymov::testing::TempDir dir;
  auto error = [&](const std::string& from, const std::string& to, const std::string& message, int line) {
    std::string text = meta;
    text.replace(text.find(from), from.size(), to);
    const std::string world = "world: world.yaml";
    text.replace(text.find(world), world.size(), "world: " + (kBench / "hanoi3/world.yaml").string());
    const fs::path file = dir.write("meta.yaml", text);
    try {
      (void)asymov::io::generateBasicProblem(file);
      ADD_FAILURE() << "no error for " << to;
    } catch (const asymov::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_EQ(e.where().line, line) << e.what();
    }
  };
  const std::string spots = "spots: [peg1/sssp-0, peg2/sssp-0, peg3/sssp-0]";
  error(spots, "spots: [disc2/sssp-0]", "spot 'disc2/sssp-0' is on a movable object", 12);
  error(spots, "spots: [peg4/sssp-0]", "has no support surface named 'peg4/sssp-0'", 12);
  error(spots, "spots: [peg1/sssp-0, peg1/sssp-0]", "duplicate spot 'peg1/sssp-0'", 12);
  // `hands`: an attachment frame of the robot.
  error("hands: [r_gripper]", "hands: [x_gripper]", "robot 'pr2' has no attachment frame named 'x_gripper'", 11);
}

}  // namespace

namespace {

// blocksworld-C's task side (examples/tamp-benchmark/blocksworld-C/meta.yaml): block a starts on
// the table, which one option of its goal names, so its start position is one more option; the
// task planner's plan then builds the tower without moving a (four moves: take and put b, take
// and put c). Without it a was taken and put back on the table first.
TEST(Generate, AGoalMetWhereTheObjectStartsIsAnOptionOfIt) {
  const fs::path dir = kBench / "blocksworld-C";
  const asymov::io::GeneratedProblem g = generatedAsCommitted(dir);
  EXPECT_NE(g.problem.find("(or (on block_a block_a-start) (on block_a block_a-goal-table) (on block_a "
                           "block_a-goal-blue) (on block_a block_a-goal-red))"),
            std::string::npos)
      << g.problem;
  EXPECT_NE(g.problem.find("\n    (on block_b block_b-goal)"), std::string::npos);  // b does not start on a
  auto run = asymov::testing::runAsymov({"plan", (dir / "domain.pddl").string(), (dir / "problem.pddl").string()});
  ASSERT_EQ(run.exitCode, 0) << run.output();
  EXPECT_EQ(run.output().find("block_a-start pr2-with-block_a-carry"), std::string::npos) << run.output();
  EXPECT_NE(run.output().find("; cost = 8"), std::string::npos) << run.output();
}

}  // namespace

namespace {

// An aside naming surfaces of movable objects gets a position per object (`o-on-OBJECT`, what it
// rests on stated symbolically), as it gets one per spot: hanoi4's disc1 may wait on disc3 or
// disc4, which no 4-disc solution can do without (before, its task plan was proven unsolvable:
// disc1's only position on a disc was its goal, on disc2).
TEST(Generate, AnAsideOnObjectsIsAPositionPerObject) {
  const fs::path dir = kBench / "hanoi4";
  const asymov::io::GeneratedProblem g = generatedAsCommitted(dir);
  for (const char* fact : {"(under disc1-on-disc3 disc3)", "(under disc1-on-disc4 disc4)",
                           "(under disc2-on-disc4 disc4)", "(at-spot disc1-at-peg2 peg2)",
                           "(at-spot disc4-start peg1)"})
    EXPECT_NE(g.problem.find(fact), std::string::npos) << fact;
  EXPECT_EQ(g.problem.find("disc1-on-disc2"), std::string::npos);  // its goal names disc2 alone
  EXPECT_EQ(g.problem.find("-aside"), std::string::npos);          // every surface named is split off
  EXPECT_FALSE(validTaskPlan(dir).empty());
}

}  // namespace
