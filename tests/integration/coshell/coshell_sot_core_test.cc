// The paper's taskCom script (§III-B) sent through the coshell to the real sot-core classes, with
// the robot's CoM coming from a client (createOutputVectorSignal) and the control read back by a
// client (createInputVectorSignal), as the decision server and a device would.
#include "sot_server_process.hh"

#include <sot/client/coshell_client.hh>

#include <gtest/gtest.h>

namespace sot::testing {
namespace {

TEST(CoshellSotCore, ThePapersTaskComScriptThroughRunAndRead) {
  const std::string name = "core/coshell";
  SotServerProcess server(name, {"--plugin", "sot-core"});
  client::CoshellClient shell(clientOptions(name));
  const int com = shell.createOutputVectorSignal("com");
  const int control = shell.createInputVectorSignal("control");
  // A robot of 4 joints whose CoM moves with the first three: Jcom = [I 0].
  shell.runAndRead(R"(new FeatureGeneric featureCom
plug coshell.com featureCom.errorIN
set featureCom.jacobianIN [3,4]((1,0,0,0),(0,1,0,0),(0,0,1,0))
new FeatureGeneric featureComDes
set featureComDes.errorIN [3](0,-0,0.64)
set featureCom.sdes featureComDes
new Task taskCom
taskCom.add featureCom
set taskCom.controlGain 2
new SOT sot
sot.push taskCom
plug sot.control coshell.control
)");
  EXPECT_EQ(shell.runAndRead("pool.listTask"), "taskCom\n");
  const std::vector<double> measured{0.01, 0.02, 0.7};
  shell.writeOutputVectorSignal(com, measured);
  // e = s − s*, ė* = −λe, and (J)^+ = [I; 0] for J = [I 0]: q̇ = [−λe; 0] (eq. 3, 8).
  const std::vector<double> desired{0, 0, 0.64};
  std::vector<double> expected(4, 0.0);
  for (int i = 0; i < 3; ++i)
    expected[static_cast<std::size_t>(i)] =
        -2 * (measured[static_cast<std::size_t>(i)] - desired[static_cast<std::size_t>(i)]);
  const std::vector<double> qdot = shell.readInputVectorSignal(control);
  ASSERT_EQ(qdot.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(qdot[i], expected[i], 1e-12) << i;
  const std::vector<double> error = shell.readVector("featureCom.error");
  ASSERT_EQ(error.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(error[i], measured[i] - desired[i], 1e-15) << i;

  // The decision server's move: remove the task; the stack is then empty and commands nothing.
  shell.run("sot.rm taskCom");
  EXPECT_EQ(shell.runAndRead("pool.listTask"), "taskCom\n");
  EXPECT_EQ(shell.runAndRead("sot.display").find("taskCom"), std::string::npos) << shell.runAndRead("sot.display");
  server.process().sendSignal(SIGTERM);
  EXPECT_EQ(server.process().wait(std::chrono::seconds(10)), 0) << server.process().output();
}

}  // namespace
}  // namespace sot::testing
