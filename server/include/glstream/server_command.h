// `glstream server`: registered on the launcher's CLI (launcher/main.cpp).
#pragma once
#include <functional>

#include <CLI/CLI.hpp>

namespace gls::server {

void add_server_command(CLI::App& app, std::function<int()>& action);

}  // namespace gls::server
