# nhms_nodes: the two ends of the LCM loop as testable pieces, run by nhms-sim and nhms-ctrl: the
# plant end (SimNode, CommandGate, the lockstep and realtime protocols) and the controller end
# (ControlNode, ControlResponder), plus the pacing clock and the scheduling the programs share.
add_library(nhms_nodes
  command_gate.cc
  control_node.cc
  controller_pairing.cc
  control_responder.cc
  deadline_clock.cc
  live_sim.cc
  lockstep_sim.cc
  peer_announcer.cc
  realtime_priority.cc
  realtime_sim.cc
  reference_publisher.cc
  setpoint_answer.cc
  sim_node.cc
  unauthenticated_senders.cc)
target_link_libraries(nhms_nodes PUBLIC nhms_core nhms_plant nhms_control nhms_transport
  PRIVATE Threads::Threads)
