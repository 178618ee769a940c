#include "lagat/training/train_log.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/csv.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

namespace {
const char* const kColumns[] = {"epoch",        "train_loss",    "train_accuracy", "val_loss",
                                "val_accuracy", "dagger_failed", "dagger_added",   "lr",
                                "samples",      "seconds"};

std::string num(double v, const char* fmt = "%.6g") {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}
std::string count(long long v) { return v < 0 ? "" : std::to_string(v); }
}  // namespace

std::string train_csv_header() {
  std::vector<std::string> h(std::begin(kColumns), std::end(kColumns));
  return csv_line(h);
}

std::string train_csv_row(const EpochRecord& r) {
  return csv_line({std::to_string(r.epoch), num(r.train_loss), num(r.train_accuracy),
                   num(r.val_loss), num(r.val_accuracy), count(r.dagger_failed),
                   count(r.dagger_added), num(r.lr), std::to_string(r.samples),
                   num(r.seconds, "%.1f")});
}

std::vector<EpochRecord> read_train_csv(const std::string& path) {
  const CsvTable t = read_csv(path);
  for (const char* c : kColumns)
    if (!t.has_column(c)) throw ParseError(path, 1, std::string("missing column ") + c);
  auto real = [&](size_t row, const char* c) {
    return t.at(row, c).empty() ? NAN : t.double_at(row, c);
  };
  auto opt_count = [&](size_t row, const char* c) {
    return t.at(row, c).empty() ? -1LL : t.int_at(row, c);
  };
  std::vector<EpochRecord> rows;
  for (size_t k = 0; k < t.rows.size(); ++k) {
    EpochRecord r;
    r.epoch = static_cast<int>(t.int_at(k, "epoch"));
    r.train_loss = real(k, "train_loss");
    r.train_accuracy = real(k, "train_accuracy");
    r.val_loss = real(k, "val_loss");
    r.val_accuracy = real(k, "val_accuracy");
    r.dagger_failed = opt_count(k, "dagger_failed");
    r.dagger_added = opt_count(k, "dagger_added");
    r.lr = real(k, "lr");
    r.samples = t.int_at(k, "samples");
    r.seconds = real(k, "seconds");
    rows.push_back(r);
  }
  return rows;
}

void write_train_csv(const std::string& path, const std::vector<EpochRecord>& rows) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << train_csv_header() << "\n";
    for (const auto& r : rows) out << train_csv_row(r) << "\n";
  });
}

}  // namespace lagat
