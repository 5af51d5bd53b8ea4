#pragma once
/// @file
/// Crash-safe CSV output for long runs.
///
/// Rows are formatted into a buffer and handed to the kernel as whole lines with one write(2) per
/// flush, and flushed at least every `flushInterval_s` of wall time and when the buffer fills. A
/// run that ends in an exception or a handled signal leaves only complete rows. A run killed
/// outright (SIGKILL, power loss) leaves every newline-terminated row complete; its last line may
/// lack the newline and be cut, because Linux may stop a multi-page write(2) to a regular file at a
/// 4 KiB page boundary when a fatal signal arrives, and a row can straddle such a boundary. Readers
/// must drop a last line without its newline (bogie's own readers do). Numbers are written with 10
/// significant digits (%.10g) unless set otherwise.

#include <chrono>
#include <string>
#include <vector>

namespace bogie {

/// One CSV text field: as it is, or in double quotes (quotes doubled) when it holds a comma, a
/// quote or a newline.
std::string csvField(const std::string& text);

class CsvWriter {
  public:
    /// Creates (truncates) PATH and writes the header line. @throws InputError if it cannot.
    CsvWriter(const std::string& path, const std::vector<std::string>& columns,
              int significantDigits = 10);
    ~CsvWriter();
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    /// Appends one row; the number of values must equal the number of columns.
    void addRow(const std::vector<double>& values);
    /// Appends one row whose first columns are text (names, labels; quoted when they hold a comma
    /// or a quote), then the numbers.
    void addRow(const std::vector<std::string>& text, const std::vector<double>& values);
    /// Appends one row of numbers followed by text columns.
    void addRow(const std::vector<double>& values, const std::vector<std::string>& trailingText);
    /// Writes the buffered complete rows to the file.
    void flush();
    std::size_t columns() const { return m_columns; }
    const std::string& path() const { return m_path; }

    double flushInterval_s = 0.5;

  private:
    void addRow(const std::vector<std::string>& text, const std::vector<double>& values,
                const std::vector<std::string>& trailing);
    void appendText(const std::string& t);
    void writeAll(const std::string& text);

    std::string m_path;
    int m_fd = -1;
    std::size_t m_columns;
    int m_digits;
    std::string m_buffer;
    /// one row's numbers and commas: at most kMaxNumberChars characters a number with its comma
    /// (writeSignificantDigits needs 32 of room; %.30g takes at most 37)
    static constexpr std::size_t kMaxNumberChars = 41;
    std::vector<char> m_scratch;
    std::chrono::steady_clock::time_point m_lastFlush;
};

}  // namespace bogie
