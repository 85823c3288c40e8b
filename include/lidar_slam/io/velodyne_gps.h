#pragma once
// The GPS track a Velodyne records: its position packets (512-byte UDP payloads) carry the
// NMEA sentence the sensor last received from its GPS ($GPRMC, or $GPGGA), at byte 206.
#include <string>

#include "lidar_slam/io/gps_log.h"

namespace lidar_slam {

/// The sentences of a capture's position packets, read as an NMEA log (line numbers are
/// packet numbers). A sentence the sensor repeats in the next packets is read once.
GpsLog read_velodyne_pcap_gps(const std::string& path, const GpsReadOptions& options = {});

}  // namespace lidar_slam
