# The viewer (src/viewer): protocol, setpoint mailbox and hand, the server with two clients, and the browser
# end-to-end test (node + playwright-core driving Debian's chromium).
if(NOT TARGET robossis_viewer_core)
  return()
endif()
robossis_add_test(test_viewer_protocol SOURCES test_viewer_protocol.cpp LIBS robossis_viewer_core)
robossis_add_test(test_viewer_mailbox SOURCES test_viewer_mailbox.cpp LIBS robossis_viewer_core)
robossis_add_test(test_viewer_server SOURCES test_viewer_server.cpp LIBS robossis_viewer_core)
