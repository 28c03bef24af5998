// milstol: the solver from the command line, through the same service code
// the HTTP server runs.
//   milstol takeoff CASE.json [--history conditions|all] [--json]
//   milstol landing CASE.json [--history conditions|all] [--json]
//   (takeoff and landing also take --accuracy faithful|converged, --tolerance X)
//   milstol told CASE.json [--json]
//   milstol deck DECK.txt [--json]
// CASE.json is the body of POST /v1/takeoff, /v1/landing or /v1/told; "-"
// reads stdin.
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "milstol/api/indented_json.hpp"
#include "milstol/api/service.hpp"
#include "summary.hpp"

namespace {

int usage() {
  std::cerr << "usage: milstol takeoff|landing CASE.json [--history conditions|all] [--json]\n"
               "                [--accuracy faithful|converged] [--tolerance 1e-8]\n"
               "       milstol told CASE.json [--json]\n"
               "       milstol deck DECK.txt [--json]\n"
               "CASE.json is the body of POST /v1/takeoff, /v1/landing or /v1/told (docs/api.md); - reads stdin.\n"
               "The report's sample aircraft is \"aircraft_id\": \"milstol-1973-sample\".\n";
  return 2;
}

std::string read_all(const std::string& path) {
  if (path == "-") return std::string(std::istreambuf_iterator<char>(std::cin), {});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

int main(int argc, char** argv) {
  using nlohmann::json;
  if (argc < 3) return usage();
  const std::string command = argv[1];
  std::string history, accuracy, tolerance;
  bool raw_json = false;
  for (int i = 3; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--json") raw_json = true;
    else if (arg == "--history" && i + 1 < argc) history = argv[++i];
    else if (arg == "--accuracy" && i + 1 < argc) accuracy = argv[++i];
    else if (arg == "--tolerance" && i + 1 < argc) tolerance = argv[++i];
    else return usage();
  }
  try {
    std::string body = read_all(argv[2]);
    milstol::api::Service service;
    milstol::api::Response response;
    if (command == "takeoff" || command == "landing") {
      if (!history.empty() || !accuracy.empty() || !tolerance.empty()) {
        json j = json::parse(body);
        if (!history.empty()) j["options"]["history"] = history;
        if (!accuracy.empty()) j["accuracy"]["mode"] = accuracy;
        if (!tolerance.empty()) j["accuracy"]["tolerance"] = std::stod(tolerance);
        body = j.dump();
      }
      response = command == "takeoff" ? service.takeoff(body) : service.landing(body);
    } else if (command == "told") {
      response = service.told(body, "", raw_json ? milstol::api::ToldFormat::json : milstol::api::ToldFormat::text);
      std::cout << (raw_json ? json::parse(response.body).dump(2) + "\n" : response.body);
      return 0;
    } else if (command == "deck") {
      response = service.deck(body);
    } else {
      return usage();
    }
    if (raw_json && command == "deck") {
      // The deck's answer has every object's members in key order: indented
      // as it is, it reads as the parsed document written with dump(2),
      // printed a piece at a time.
      milstol::api::write_indented_json(response.body, [](std::string_view piece) {
        std::cout.write(piece.data(), static_cast<std::streamsize>(piece.size()));
      });
      std::cout << "\n";
      return 0;
    }
    const json out = json::parse(response.body);
    if (raw_json) {
      std::cout << out.dump(2) << "\n";
      return 0;
    }
    if (command == "deck") {
      for (const auto& run : out.at("runs"))
        for (const auto& c : run.at("cases")) {
          std::cout << "W = " << c.at("weight_lb") << " LB, HF = " << c.at("runway_altitude_ft") << " FT\n";
          if (c.contains("takeoff")) std::cout << milstol::cli::takeoff_summary(c.at("takeoff"));
          if (c.contains("landing")) std::cout << milstol::cli::landing_summary(c.at("landing"));
        }
      return 0;
    }
    const json& result = out.at("result");
    std::cout << (command == "takeoff" ? milstol::cli::takeoff_summary(result)
                                       : milstol::cli::landing_summary(result));
    if (result.contains("history")) std::cout << "\n" << milstol::cli::history_table(result.at("history"));
    return 0;
  } catch (const milstol::api::Problem& p) {
    std::cerr << "milstol: " << p.title << ": " << p.detail << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "milstol: " << e.what() << "\n";
    return 1;
  }
}
