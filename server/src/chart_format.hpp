#pragma once
#include "milstol/api/service.hpp"

namespace httplib {
struct Request;
}

namespace milstol::server {

// What a chart request asks for: ?format=json|csv, else the Accept header
// (CSV when it names text/csv and does not prefer JSON; never a 406), and
// ?table=points|weight-limits for the CSV. A value it does not take is a 400.
api::ChartFormat chart_format(const httplib::Request& req);

}  // namespace milstol::server
