// The comma-separated tables every stage reads (index.csv, expert.csv,
// results.csv): parse; a parsed table reads back the same from its own lines;
// every typed field access and the index rules end in a value or lagat::Error.
#include "fuzz_util.hpp"
#include "lagat/mapf/instance_index.hpp"
#include "lagat/util/csv.hpp"

namespace lagat::fuzz {

void check_tables(const std::string& t) {
  value_or_error([&] {
    const lagat::CsvTable table = lagat::parse_csv(t, "fuzz.csv");
    std::string lines = lagat::csv_line(table.header) + "\n";
    for (const auto& row : table.rows) lines += lagat::csv_line(row) + "\n";
    const lagat::CsvTable again = lagat::parse_csv(lines, "again.csv");
    if (again.header != table.header || again.rows != table.rows)
      fail("csv_line does not round-trip");
    for (size_t r = 0; r < table.rows.size(); ++r)
      for (const std::string& c : table.header) {
        value_or_error([&] { table.int_at(r, c); });
        value_or_error([&] { table.double_at(r, c); });
      }
    const lagat::InstanceIndex index = lagat::index_from_table(table);
    for (const lagat::IndexRow& row : index.rows) {
      index.map_path(row);
      index.scen_path(row);
    }
    lagat::index_fingerprint(index);
  });
}

}  // namespace lagat::fuzz

LAGAT_FUZZ_ENTRY(lagat::fuzz::check_tables)
