# previs::control - network input: the Modbus TCP protocol (pure), its server on an I/O thread;
# Art-Net and sACN (packets and their merge pure, their sockets on an I/O thread); and the client
# and the chases the console and the tests use.
add_library(previs_control
  src/artnet.cpp
  src/chase.cpp
  src/dmx_receiver.cpp
  src/dmx_sender.cpp
  src/e131.cpp
  src/modbus_access.cpp
  src/modbus_client.cpp
  src/modbus_protocol.cpp
  src/modbus_sender.cpp
  src/modbus_server.cpp
  src/net_input.cpp
  src/network.cpp
  src/poll_reply_limit.cpp
  src/slot_writes.cpp
  src/source_merge.cpp
)
add_library(previs::control ALIAS previs_control)
target_include_directories(previs_control PUBLIC include)
target_link_libraries(previs_control PUBLIC previs::core PkgConfig::MODBUS)
