#include "store/AuditReport.h"

#include <sstream>

namespace fj::store {

using json = nlohmann::json;

std::string to_string(Severity s) {
  return s == Severity::kError ? "error" : "warning";
}

std::size_t AuditReport::errors() const {
  std::size_t n = 0;
  for (const auto& f : findings) n += f.severity == Severity::kError;
  return n;
}

std::size_t AuditReport::warnings() const {
  return findings.size() - errors();
}

namespace {

void text_node(const LineageNode& n, int depth, std::ostringstream& out) {
  const std::string pad(static_cast<std::size_t>(2 * depth), ' ');
  std::size_t errors = 0, warnings = 0;
  for (const auto& f : n.findings) (f.severity == Severity::kError ? errors : warnings)++;
  const std::string status = errors     ? "[" + std::to_string(errors) + " ERROR(S)]"
                             : warnings ? "[OK, " + std::to_string(warnings) + " warning(s)]"
                                        : "[OK]";
  if (n.kind == "figure") {
    out << pad << "figure " << n.file << "  " << status << "\n";
    if (!n.key.empty()) out << pad << "    sha256  " << n.key << "\n";
  } else {
    out << pad << (n.stage.empty() ? "?" : n.stage) << " " << n.key;
    if (n.repeated) {
      out << "  (shown above)\n";
      return;
    }
    out << "  " << status << "\n";
    if (!n.file.empty()) out << pad << "    file    " << n.file << "\n";
    if (!n.parameters.empty()) out << pad << "    params  " << n.parameters << "\n";
  }
  if (!n.code.empty()) out << pad << "    code    " << n.code << "\n";
  if (!n.made.empty()) out << pad << "    made    " << n.made << "\n";
  for (const auto& f : n.findings)
    out << pad << "    " << (f.severity == Severity::kError ? "ERROR   " : "warning ") << f.check
        << ": " << f.message << "\n";
  if (!n.inputs.empty()) out << pad << "    inputs\n";
  for (const auto& in : n.inputs) text_node(in, depth + 3, out);
}

json finding_json(const Finding& f) {
  return {{"severity", to_string(f.severity)},
          {"check", f.check},
          {"subject", f.subject},
          {"message", f.message}};
}

json node_json(const LineageNode& n) {
  json findings = json::array();
  for (const auto& f : n.findings) findings.push_back(finding_json(f));
  json inputs = json::array();
  for (const auto& in : n.inputs) inputs.push_back(node_json(in));
  std::size_t errors = 0;
  for (const auto& f : n.findings) errors += f.severity == Severity::kError;
  return {{"kind", n.kind},
          {"file", n.file},
          {"stage", n.stage},
          {"key", n.key},
          {"parameters", n.parameters},
          {"code", n.code},
          {"made", n.made},
          {"repeated", n.repeated},
          {"ok", errors == 0},
          {"findings", findings},
          {"inputs", inputs}};
}

}  // namespace

json AuditReport::to_json() const {
  json findings_json = json::array();
  for (const auto& f : findings) findings_json.push_back(finding_json(f));
  return {{"ok", ok()},
          {"errors", errors()},
          {"warnings", warnings()},
          {"log_lines", log_lines},
          {"log_head", log_head},
          {"artifacts_checked", artifacts_checked},
          {"findings", findings_json},
          {"lineage", lineage ? node_json(*lineage) : json(nullptr)}};
}

std::string AuditReport::to_text() const {
  std::ostringstream out;
  if (lineage) {
    text_node(*lineage, 0, out);
    out << "\n";
  }
  for (std::size_t k = 0; k + lineage_findings < findings.size(); ++k) {
    const Finding& f = findings[k];
    out << (f.severity == Severity::kError ? "ERROR   " : "warning ") << f.check << "  "
        << f.subject << ": " << f.message << "\n";
  }
  out << "audit: " << log_lines << " log lines (head " << log_head.substr(0, 16) << "), "
      << artifacts_checked << " artifacts checked, " << errors() << " error(s), " << warnings()
      << " warning(s): " << (ok() ? "OK" : "FAILED") << "\n";
  return out.str();
}

}  // namespace fj::store
