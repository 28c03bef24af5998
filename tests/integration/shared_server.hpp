#pragma once
// A server process shared by the tests of one suite: stopped after the last
// of them, with its exit checked (a sanitizer's report, or any failure to
// stop cleanly, shows here).
#include <gtest/gtest.h>

#include "server_process.hpp"

namespace milstol::testing_support {

inline void stop_shared_server(ServerProcess*& server) {
  const int code = server->stop();
  EXPECT_EQ(code, 0) << server->log().substr(0, 8000);
  delete server;
  server = nullptr;
}

}  // namespace milstol::testing_support
