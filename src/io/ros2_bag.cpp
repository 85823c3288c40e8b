#include "lidar_slam/io/ros2_bag.h"

#include <sqlite3.h>
#include <filesystem>

#include "lidar_slam/common/error.h"

namespace lidar_slam {

struct Ros2Db3::Db {
  sqlite3* db = nullptr;
  sqlite3_stmt* messages = nullptr;
  sqlite3_stmt* by_id = nullptr;
  ~Db() {
    if (messages != nullptr) sqlite3_finalize(messages);
    if (by_id != nullptr) sqlite3_finalize(by_id);
    if (db != nullptr) sqlite3_close(db);
  }
};

namespace {

namespace fs = std::filesystem;

// A bag folder names its storage file in metadata.yaml (bag_file_of).
std::string db3_of(const std::string& path) {
  const BagFile file = bag_file_of(path);
  if (file.storage != "sqlite3") {
    throw_input_error(file.path, -1, "storage '" + file.storage + "' is not sqlite3");
  }
  return file.path;
}

[[noreturn]] void sql_fail(sqlite3* db, const std::string& path, const std::string& doing) {
  throw_input_error(
      path, -1, "not a readable rosbag2 sqlite3 file (" + doing + ": " + sqlite3_errmsg(db) + ")");
}

sqlite3_stmt* prepare(sqlite3* db, const std::string& path, const char* sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) sql_fail(db, path, sql);
  return s;
}

std::string text_column(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t != nullptr ? reinterpret_cast<const char*>(t) : "";
}

std::vector<BagTopic> read_topics(sqlite3* db, const std::string& path) {
  std::vector<BagTopic> topics;
  sqlite3_stmt* s = prepare(db, path, "SELECT id, name, type, serialization_format FROM topics");
  int rc;
  while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
    topics.push_back(
        {text_column(s, 1), text_column(s, 2), text_column(s, 3), sqlite3_column_int64(s, 0), 0});
  }
  sqlite3_finalize(s);
  if (rc != SQLITE_DONE) sql_fail(db, path, "reading topics");
  s = prepare(db, path,
              "SELECT topic_id, COUNT(*), MIN(timestamp), MAX(timestamp) FROM messages "
              "GROUP BY topic_id");
  while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
    for (BagTopic& t : topics) {
      if (t.id != sqlite3_column_int64(s, 0)) continue;
      t.messages = sqlite3_column_int64(s, 1);
      t.first_ns = sqlite3_column_int64(s, 2);
      t.last_ns = sqlite3_column_int64(s, 3);
    }
  }
  sqlite3_finalize(s);
  if (rc != SQLITE_DONE) sql_fail(db, path, "counting messages");
  return topics;
}

}  // namespace

Ros2Db3::Ros2Db3(const std::string& path) : db_(std::make_unique<Db>()), path_(db3_of(path)) {
  std::error_code ec;
  if (!fs::is_regular_file(path_, ec)) throw_input_error(path_, -1, "no such file");
  if (sqlite3_open_v2(path_.c_str(), &db_->db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sql_fail(db_->db, path_, "opening");
  }
  topics_ = read_topics(db_->db, path_);
}

Ros2Db3::~Ros2Db3() = default;

void Ros2Db3::start(const BagTopic& topic, std::size_t prefix_bytes) {
  if (db_->messages != nullptr) sqlite3_finalize(db_->messages);
  // substr() of a blob is a blob: only the prefix is copied out of sqlite.
  db_->messages = prepare(db_->db, path_,
                          "SELECT id, timestamp, CASE WHEN ?2 > 0 THEN substr(data, 1, ?2) "
                          "ELSE data END FROM messages WHERE topic_id = ?1 ORDER BY timestamp, id");
  sqlite3_bind_int64(db_->messages, 1, topic.id);
  sqlite3_bind_int64(db_->messages, 2, static_cast<sqlite3_int64>(prefix_bytes));
}

void Ros2Db3::read_message(std::int64_t id, BagMessage& m) {
  if (db_->by_id == nullptr) {
    db_->by_id = prepare(db_->db, path_, "SELECT timestamp, data FROM messages WHERE id = ?");
  }
  sqlite3_reset(db_->by_id);
  sqlite3_bind_int64(db_->by_id, 1, id);
  const int rc = sqlite3_step(db_->by_id);
  if (rc == SQLITE_DONE)
    throw_input_error(path_, -1, "message " + std::to_string(id) + " vanished");
  if (rc != SQLITE_ROW) sql_fail(db_->db, path_, "reading message " + std::to_string(id));
  m.id = id;
  m.stamp_ns = sqlite3_column_int64(db_->by_id, 0);
  const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(db_->by_id, 1));
  const int n = sqlite3_column_bytes(db_->by_id, 1);
  m.data.assign(blob, blob + n);
  sqlite3_reset(db_->by_id);
}

bool Ros2Db3::next(BagMessage& m) {
  if (db_->messages == nullptr) return false;
  const int rc = sqlite3_step(db_->messages);
  if (rc == SQLITE_DONE) return false;
  if (rc != SQLITE_ROW) sql_fail(db_->db, path_, "reading messages");
  m.id = sqlite3_column_int64(db_->messages, 0);
  m.stamp_ns = sqlite3_column_int64(db_->messages, 1);
  const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(db_->messages, 2));
  const int n = sqlite3_column_bytes(db_->messages, 2);
  m.data.assign(blob, blob + n);
  return true;
}

}  // namespace lidar_slam
