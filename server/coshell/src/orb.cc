#include <sot/coshell/orb.hh>

namespace sot::coshell {

CORBA::ORB_var initOrb(const std::vector<std::string>& orbArguments) {
  std::vector<std::string> storage = orbArguments;
  if (storage.empty()) storage.push_back("sot");
  std::vector<char*> argv;
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  int argc = static_cast<int>(storage.size());
  try {
    return CORBA::ORB_init(argc, argv.data());
  } catch (const CORBA::Exception& e) {
    throw CorbaError("cannot initialise the ORB: " + describe(e));
  }
}

std::string describe(const CORBA::Exception& error) {
  std::string text = error._name();
  if (const auto* system = CORBA::SystemException::_downcast(&error)) {
    if (const char* minor = system->NP_minorString()) text += std::string(" (") + minor + ")";
  }
  return text;
}

}  // namespace sot::coshell
