#include "pera/cli/certificate_command.hpp"

#include <csignal>
#include <exception>
#include <filesystem>
#include <memory>
#include <ostream>
#include <system_error>

#include "exit_codes.hpp"
#include "pera/common/atomic_file.hpp"
#include "pera/common/printable_text.hpp"
#include "pera/io/certificate_report.hpp"
#include "stop_signal.hpp"

namespace pera::cli {

namespace {

// A stopped check writes no certificate. What an earlier check left at `file` goes too (as a
// finished check would have replaced it): a file there afterwards would pass for this one's.
// Only a regular file or a symlink (the link itself, as the rename of a finished check would
// replace it, never what it points to); anything else there (/dev/null, a folder) a finished
// check could not have written, and is left alone. Returns whether one was removed.
bool remove_earlier_certificate(const std::string& file) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::symlink_status(file, ec);
  if (ec || !(std::filesystem::is_regular_file(st) || std::filesystem::is_symlink(st))) {
    return false;
  }
  return std::filesystem::remove(file, ec) && !ec;
}

}  // namespace

int certificate_command(const scenario::Setup& setup, const std::string& file, std::ostream& out,
                        std::ostream& err, const std::atomic<bool>* stop) {
  const scenario::Scenario& scenario = setup.scenario();
  std::shared_ptr<const analysis::TorqueCertificate> c;
  try {
    c = setup.certificate(true, stop);
  } catch (const std::exception& e) {
    err << "pera: "
        << common::without_control_characters(scenario.source + ": --certificate: " + e.what())
        << "\n";
    return kBadInput;
  }
  if (c->interrupted) {
    const int sig = g_signal != 0 ? static_cast<int>(g_signal) : SIGINT;
    const bool removed = remove_earlier_certificate(file);
    err << "pera: "
        << common::without_control_characters(
               scenario.source + ": " + signal_name(sig) +
               ": the certificate was stopped before it finished; nothing written to " + file +
               (removed ? " (the file already there was removed: it would pass for this check's)"
                        : ""))
        << "\n";
    return kSignalBase + sig;
  }
  out << io::format_certificate_table(setup, *c, setup.certificate_seconds());
  try {
    common::write_file_atomically(file, io::format_certificate_yaml(setup, *c));
  } catch (const std::exception& e) {
    err << "pera: "
        << common::without_control_characters(scenario.source +
                                              ": the certificate could not be written to " + file +
                                              " (" + e.what() + ")")
        << "\n";
    return kOutputError;
  }
  out << "  certificate written to " << file << "\n";
  return kOk;
}

}  // namespace pera::cli
