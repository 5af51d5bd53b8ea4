#include "bogie/io/csv_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>

#include "bogie/common/errors.h"
#include "bogie/io/significant_digits.h"

namespace bogie {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns,
                     int significantDigits)
    : m_path(path), m_columns(columns.size()), m_digits(significantDigits) {
    m_fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (m_fd < 0) {
        throw InputError(path, 0,
                         std::string("cannot create output file (") + std::strerror(errno) +
                             "); check that the output folder exists and is writable");
    }
    std::string header;
    for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
    header += "\n";
    writeAll(header);
    m_lastFlush = std::chrono::steady_clock::now();
}

CsvWriter::~CsvWriter() {
    try {
        flush();
    } catch (...) {
    }
    if (m_fd >= 0) ::close(m_fd);
}

void CsvWriter::addRow(const std::vector<double>& values) { addRow({}, values); }

void CsvWriter::addRow(const std::vector<double>& values,
                       const std::vector<std::string>& trailingText) {
    addRow({}, values, trailingText);
}

void CsvWriter::addRow(const std::vector<std::string>& text, const std::vector<double>& values) {
    addRow(text, values, {});
}

std::string csvField(const std::string& t) {
    if (t.find_first_of(",\"\n") == std::string::npos) return t;
    std::string q = "\"";
    for (char c : t) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + '"';
}

void CsvWriter::appendText(const std::string& t) { m_buffer += csvField(t); }

void CsvWriter::addRow(const std::vector<std::string>& text, const std::vector<double>& values,
                       const std::vector<std::string>& trailing) {
    if (text.size() + values.size() + trailing.size() != m_columns) {
        throw std::logic_error("CsvWriter: row has " +
                               std::to_string(text.size() + values.size() + trailing.size()) +
                               " values for " + std::to_string(m_columns) + " columns");
    }
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (i) m_buffer += ',';
        appendText(text[i]);
    }
    // the numbers with their commas into one scratch row, then one append: the same characters
    // as %.<digits>g (std::to_chars), faster (significant_digits.h)
    if (!values.empty()) {
        m_scratch.resize(values.size() * kMaxNumberChars);
        char* const begin = m_scratch.data();
        char* p = begin;
        for (std::size_t i = 0; i < values.size(); ++i) {
            *p = ',';
            p += i || !text.empty() ? 1 : 0;
            p = writeSignificantDigits(p, p + kMaxNumberChars - 1, values[i], m_digits);
        }
        m_buffer.append(begin, static_cast<std::size_t>(p - begin));
    }
    for (std::size_t i = 0; i < trailing.size(); ++i) {
        if (i || !text.empty() || !values.empty()) m_buffer += ',';
        appendText(trailing[i]);
    }
    m_buffer += '\n';
    const auto now = std::chrono::steady_clock::now();
    if (m_buffer.size() > (1u << 16) ||
        std::chrono::duration<double>(now - m_lastFlush).count() > flushInterval_s) {
        flush();
    }
}

void CsvWriter::flush() {
    if (m_buffer.empty()) return;
    writeAll(m_buffer);
    m_buffer.clear();
    m_lastFlush = std::chrono::steady_clock::now();
}

void CsvWriter::writeAll(const std::string& text) {
    // One write(2) of whole lines; loop only on a short write (then the tail follows at once).
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(m_fd, text.data() + done, text.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw InputError(m_path, 0, std::string("write failed (") + std::strerror(errno) + ")");
        }
        done += static_cast<std::size_t>(n);
    }
}

}  // namespace bogie
