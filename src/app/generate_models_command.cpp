// `spudsim generate-models`: the committed meshes in models/ are this command's output (see models/README.md).
#include <exception>
#include <iostream>

#include "app/commands.h"
#include "device/metering_device.h"
#include "device/potato_shapes.h"

namespace spudsim {

int generate_models_command(const std::string& folder) {
  try {
    write_device_models(folder + "/device");
    write_potato_models(folder + "/potatoes", 10);  // resolution 10: the committed files
    std::cout << "wrote " << folder << "/device/*.obj and " << folder << "/potatoes/*.obj\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "spudsim generate-models: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace spudsim
