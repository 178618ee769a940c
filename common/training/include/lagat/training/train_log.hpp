#pragma once
// train.csv: one row per finished epoch. Torch-free.
#include <string>
#include <vector>

namespace lagat {

struct EpochRecord {
  int epoch = 0;  // 1-based
  double train_loss = 0, train_accuracy = 0;
  double val_loss = 0, val_accuracy = 0;  // NaN when there is no validation split
  // DAgger round of this epoch: instances whose rollout failed, episodes added;
  // -1 when no round ran (written as empty fields).
  long long dagger_failed = -1, dagger_added = -1;
  double lr = 0;          // learning rate at the epoch's last step
  long long samples = 0;  // agent-observations trained on
  double seconds = 0;
};

std::string train_csv_header();
std::string train_csv_row(const EpochRecord& r);
// The rows of an existing train.csv (for --resume); throws ParseError on a bad file.
std::vector<EpochRecord> read_train_csv(const std::string& path);
void write_train_csv(const std::string& path, const std::vector<EpochRecord>& rows);  // atomic

}  // namespace lagat
