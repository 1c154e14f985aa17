#include "pera/cli/certificate_command.hpp"

#include <exception>
#include <memory>
#include <ostream>

#include "exit_codes.hpp"
#include "pera/common/atomic_file.hpp"
#include "pera/common/printable_text.hpp"
#include "pera/io/certificate_report.hpp"

namespace pera::cli {

int certificate_command(const scenario::Setup& setup, const std::string& file, std::ostream& out,
                        std::ostream& err) {
  const scenario::Scenario& scenario = setup.scenario();
  std::shared_ptr<const analysis::TorqueCertificate> c;
  try {
    c = setup.certificate(true);
  } catch (const std::exception& e) {
    err << "pera: "
        << common::without_control_characters(scenario.source + ": --certificate: " + e.what())
        << "\n";
    return kBadInput;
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
