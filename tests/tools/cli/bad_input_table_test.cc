// The README's table of bad inputs, run row by row: each command from the repository root with
// $OUT a fresh folder and $FIFO a named pipe made for the row (outside $OUT), checking the exit
// status, the first line on stderr, and that a failed run wrote nothing. The table is the
// test's data, so the docs cannot drift from the program.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/temp_files.h"

namespace {

struct Row {
  std::string input, command, message;
  int status = -1;
};

std::string ReplaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return text;
}

// Splits "| a | b | c |" into {"a", "b", "c"} (no cell holds " | ").
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  if (line.size() < 4 || line.rfind("| ", 0) != 0 || line.substr(line.size() - 2) != " |") {
    return cells;
  }
  const std::string inner = line.substr(2, line.size() - 4);
  for (std::size_t start = 0;;) {
    const std::size_t bar = inner.find(" | ", start);
    cells.push_back(
        inner.substr(start, bar == std::string::npos ? std::string::npos : bar - start));
    if (bar == std::string::npos) break;
    start = bar + 3;
  }
  return cells;
}

// The text inside `...`, or "" if 'cell' is not one code span.
std::string Code(const std::string& cell) {
  if (cell.size() < 2 || cell.front() != '`' || cell.back() != '`') return "";
  return cell.substr(1, cell.size() - 2);
}

// The rows | input | `odolab ARGS` | STATUS | `MESSAGE` | between the table's markers.
std::vector<Row> ReadTable(const std::filesystem::path& readme) {
  std::istringstream in(odolab::testing::ReadAll(readme));
  std::vector<Row> rows;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("<!-- bad-input-table:begin", 0) == 0) inside = true;
    if (line.rfind("<!-- bad-input-table:end", 0) == 0) inside = false;
    const std::vector<std::string> cells = Cells(line);
    if (!inside || cells.size() != 4) continue;
    const std::string command = Code(cells[1]);
    if (command.rfind("odolab ", 0) != 0) continue;  // the header and the rule
    rows.push_back({cells[0], command.substr(7), Code(cells[3]), std::stoi(cells[2])});
  }
  return rows;
}

TEST(BadInputTableTest, EveryRowGetsItsStatusAndMessageAndWritesNothing) {
  const std::filesystem::path root = std::filesystem::path(ODOLAB_TEST_WORLDS_DIR).parent_path();
  const std::vector<Row> rows = ReadTable(root / "README.md");
  ASSERT_GE(rows.size(), 30u) << "the README's bad-input table was not found";
  const auto dir = odolab::testing::FreshDir();
  int index = 0;
  for (const Row& row : rows) {
    const std::filesystem::path out = dir / std::to_string(index);
    const std::filesystem::path fifo = dir / ("fifo" + std::to_string(index++));
    std::filesystem::create_directories(out);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const auto substitute = [&](const std::string& text) {
      return ReplaceAll(ReplaceAll(text, "$OUT", out.string()), "$FIFO", fifo.string());
    };
    // A run that opened the FIFO would block for ever: the timeout turns that into a failure.
    const std::string command = "cd '" + root.string() + "' && timeout 60 " + ODOLAB_TEST_BINARY +
                                " " + substitute(row.command) + " 2>&1 >/dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string err;
    std::array<char, 4096> buffer;
    for (std::size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) {
      err.append(buffer.data(), n);
    }
    const int status = pclose(pipe);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    EXPECT_EQ(code, row.status) << row.input << ": " << row.command << "\n" << err;
    const std::string first_line = err.substr(0, err.find('\n'));
    EXPECT_EQ(first_line, substitute(row.message)) << row.input << ": " << row.command;
    if (row.status != 0) {
      for (const auto& entry : std::filesystem::recursive_directory_iterator(out)) {
        EXPECT_FALSE(entry.is_regular_file()) << row.input << " wrote " << entry.path();
      }
    }
  }
}

}  // namespace
