#pragma once

#include <filesystem>
#include <string>

#include "knowteam/servicerobots/World.hpp"

namespace knowteam::servicerobots::test {

std::filesystem::path smallMapDir();
std::filesystem::path departmentDir();

// apps/servicerobots/examples/maps/small: Small.tmx + Objects.conf.
World smallWorld();
// ../shared/maps/department: Department.tmx + Objects.conf.
World departmentWorld();

std::string readFile(const std::filesystem::path& file);
// Writes `text` to a fresh file under the test's temporary folder and returns its path.
std::filesystem::path writeTemp(const std::string& name, const std::string& text);

// Agents, doors and cups in one line, to see that a refusal changed nothing.
std::string snapshot(const World& world);

}  // namespace knowteam::servicerobots::test
