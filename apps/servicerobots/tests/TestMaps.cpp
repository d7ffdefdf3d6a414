#include "TestMaps.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "knowteam/servicerobots/ObjectsFile.hpp"
#include "knowteam/servicerobots/TmxLoader.hpp"

namespace knowteam::servicerobots::test {

std::filesystem::path smallMapDir() {
  return std::filesystem::path(KNOWTEAM_SOURCE_DIR) / "apps/servicerobots/examples/maps/small";
}

std::filesystem::path departmentDir() {
  return std::filesystem::path(KNOWTEAM_SHARED_DIR) / "maps/department";
}

World smallWorld() {
  const auto objects = smallMapDir() / "Objects.conf";
  return World(loadTmxMap(smallMapDir() / "Small.tmx"), loadObjects(objects), objects.string());
}

World departmentWorld() {
  const auto objects = departmentDir() / "Objects.conf";
  return World(loadTmxMap(departmentDir() / "Department.tmx"), loadObjects(objects),
               objects.string());
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(::testing::TempDir()) / "srsim" /
                   (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::create_directories(dir);
  const auto file = dir / name;
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

std::string snapshot(const World& world) {
  std::string s;
  for (const auto& a : world.agents())
    s += "a" + std::to_string(a.id) + toString(a.cell) +
         (a.carrying ? "+" + std::to_string(*a.carrying) : "") + " ";
  for (const auto& d : world.doors())
    s += "d" + std::to_string(d.id) + (d.open ? "o " : "c ");
  for (const auto& c : world.cups())
    s += "c" + std::to_string(c.id) + (c.cell ? toString(*c.cell) : "") +
         (c.carrier ? "@" + std::to_string(*c.carrier) : "") + " ";
  return s;
}

}  // namespace knowteam::servicerobots::test
