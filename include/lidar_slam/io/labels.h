#pragma once
// SemanticKITTI-style per-point labels: one little-endian uint32 per point, the low 16 bits
// the class id, the high 16 the instance id.
#include <cstdint>
#include <string>
#include <vector>

namespace lidar_slam {

namespace label_id {
constexpr std::uint32_t kUnlabelled = 0;
constexpr std::uint32_t kCar = 10;
constexpr std::uint32_t kBus = 13;
constexpr std::uint32_t kTruck = 18;
constexpr std::uint32_t kPerson = 30;
constexpr std::uint32_t kBicyclist = 31;
constexpr std::uint32_t kRoad = 40;
constexpr std::uint32_t kParking = 44;
constexpr std::uint32_t kSidewalk = 48;
constexpr std::uint32_t kOtherGround = 49;
constexpr std::uint32_t kBuilding = 50;
constexpr std::uint32_t kVegetation = 70;
constexpr std::uint32_t kTerrain = 72;
constexpr std::uint32_t kPole = 80;
constexpr std::uint32_t kCeiling = 90;  ///< not in SemanticKITTI; indoor scenes of the simulator
constexpr std::uint32_t kTable = 91;    ///< not in SemanticKITTI; indoor scenes of the simulator
// SemanticKITTI's moving classes: the same road users while they move in the scan.
constexpr std::uint32_t kMovingCar = 252;
constexpr std::uint32_t kMovingBicyclist = 253;
constexpr std::uint32_t kMovingPerson = 254;
constexpr std::uint32_t kMovingMotorcyclist = 255;
constexpr std::uint32_t kMovingOnRails = 256;
constexpr std::uint32_t kMovingBus = 257;
constexpr std::uint32_t kMovingTruck = 258;
constexpr std::uint32_t kMovingOtherVehicle = 259;
}  // namespace label_id

/// True for the SemanticKITTI ground classes (road, parking, sidewalk, other-ground, terrain).
bool is_ground_label(std::uint32_t label);
/// True for the SemanticKITTI moving classes (252 moving-car .. 259 moving-other-vehicle).
bool is_moving_label(std::uint32_t label);

std::vector<std::uint32_t> read_labels(const std::string& path);
void write_labels(const std::string& path, const std::vector<std::uint32_t>& labels);

}  // namespace lidar_slam
