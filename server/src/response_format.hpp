#pragma once
#include "http_request.hpp"
#include "milstol/api/service.hpp"

namespace milstol::server {

// The formats of the routes that answer more than JSON. Each takes
// ?format=json|<other>, else the Accept header (the other when it names its
// media type and does not prefer JSON; never a 406). A value it does not
// take is a 400.

// Charts: json or csv (text/csv), and ?table=points|weight-limits for the CSV.
api::ChartFormat chart_format(const HttpRequest& req);
// The TOLD card: json or text (text/plain), the card a crew prints.
api::ToldFormat told_format(const HttpRequest& req);

}  // namespace milstol::server
