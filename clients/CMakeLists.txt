# Clients of the engine and (later) of the server.
add_subdirectory(cli)
