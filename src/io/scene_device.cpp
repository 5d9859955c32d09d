// `device:` section: the metering device's chain, spoon assemblies and sensors (src/device/).
#include <stdexcept>

#include "io/mesh_loader.h"
#include "io/scene_sections.h"

namespace spudsim {

Box3 read_box3(const Field& box) {
  box.allow_only({"lo", "hi"});
  Box3 b{box.at("lo").vec3(), box.at("hi").vec3()};
  if (!(b.lo.array() < b.hi.array()).all()) box.fail("expected lo < hi in every coordinate");
  return b;
}

namespace {

Vec2 read_vec2(const Field& f) {
  const std::vector<double> v = f.numbers(2);
  return Vec2(v[0], v[1]);
}

int read_count(const Field& f, long long lo, long long hi, const char* what) {
  const long long n = f.integer();
  if (n < lo || n > hi) f.fail(std::string("expected ") + what);
  return int(n);
}

void read_chain(const Field& f, ChainSpec& c) {
  f.allow_only({"pitch", "links", "speed", "speed_model", "path_model", "drive", "drive_phase", "sprockets",
                "tensioner", "plane_origin", "vibration"});
  if (const auto v = f.get("pitch")) c.pitch = v->positive();
  if (const auto v = f.get("links")) c.links = read_count(*v, 3, 100000, "a whole number of links >= 3");
  if (const auto v = f.get("speed")) {
    c.speed = v->positive();
    v->between(1e-3, 20.0, "the paper's chains run at 0.26-0.64 m/s; past 20 m/s the value is a unit mistake");
  }
  if (const auto v = f.get("speed_model"))
    c.speed_model = v->choice({"chordal", "uniform"}) == 0 ? ChainSpeedModel::kChordal : ChainSpeedModel::kUniform;
  if (const auto v = f.get("path_model"))
    c.path_model =
        v->choice({"link_polygon", "smooth_arc"}) == 0 ? ChainPathModel::kLinkPolygon : ChainPathModel::kSmoothArc;
  if (const auto v = f.get("drive")) c.drive = v->text();
  if (const auto v = f.get("drive_phase")) c.drive_phase = v->number();
  if (const auto v = f.get("plane_origin")) c.plane_origin = v->vec3();
  if (const auto v = f.get("vibration")) {
    v->allow_only({"amplitude", "frequency", "wavelength"});
    c.vibration.amplitude = v->at("amplitude").non_negative();                            // m
    c.vibration.frequency = v->at("frequency").non_negative();                            // Hz
    if (const auto w = v->get("wavelength")) c.vibration.wavelength = w->non_negative();  // m
    // The guard stands spoon_clearance (12 mm by default, device_geometry.h) outside the spoons' sweep: a
    // shaking near it would drive the spoons into the static parts, so 10 mm is the cap.
    if (c.vibration.amplitude > 0.01)
      v->at("amplitude").fail("expected an amplitude in [0, 0.01] m (the spoons' clearance to the guard is 12 mm)");
  }
  if (const auto list = f.get("sprockets")) {
    c.sprockets.clear();
    for (const Field& s : list->items()) {
      s.allow_only({"name", "centre", "teeth"});
      Sprocket sprocket;
      sprocket.name = s.at("name").text();
      sprocket.centre = read_vec2(s.at("centre"));
      sprocket.teeth = read_count(s.at("teeth"), 3, 1000, "a whole number of teeth >= 3");
      c.sprockets.push_back(sprocket);
    }
  }
  if (const auto t = f.get("tensioner")) {
    if (!t->is_map() && t->text() == "none") {
      c.tensioner.reset();
    } else {
      t->allow_only({"sprocket", "direction"});
      c.tensioner = t->at("sprocket").text();
      if (const auto d = t->get("direction")) c.tensioner_direction = read_vec2(*d);
      if (!(c.tensioner_direction.norm() > 0.0)) t->at("direction").fail("expected a non-zero direction [x, z]");
    }
  }
}

void read_spoon_dims(const Field& f, SpoonAssemblyDims& d) {
  f.allow_only({"small_spoon_diameter", "small_spoon_depth", "small_spoon_hole", "large_spoon_width",
                "large_spoon_depth", "large_spoon_length", "mount_height", "small_spoon_offset", "end_plate_lip",
                "end_plate_flare_deg", "rack_cheek_reach", "rack_cheek_gap", "large_spoon_tilt_deg", "resolution"});
  if (const auto v = f.get("small_spoon_diameter")) d.small_spoon_diameter = v->positive();
  if (const auto v = f.get("small_spoon_depth")) d.small_spoon_depth = v->positive();
  if (const auto v = f.get("small_spoon_hole")) d.small_spoon_hole = v->non_negative();
  if (const auto v = f.get("large_spoon_width")) d.large_spoon_width = v->positive();
  if (const auto v = f.get("large_spoon_depth")) d.large_spoon_depth = v->positive();
  if (const auto v = f.get("large_spoon_length")) d.large_spoon_length = v->positive();
  if (const auto v = f.get("mount_height")) d.mount_height = v->positive();
  if (const auto v = f.get("small_spoon_offset")) d.small_spoon_offset = v->number();
  if (const auto v = f.get("end_plate_lip")) d.end_plate_lip = v->non_negative();
  if (const auto v = f.get("end_plate_flare_deg")) d.end_plate_flare_deg = v->between(0.0, 45.0);
  if (const auto v = f.get("rack_cheek_reach")) d.rack_cheek_reach = v->between(0.0, 0.06);
  if (const auto v = f.get("rack_cheek_gap")) d.rack_cheek_gap = v->between(0.0, 0.02);
  if (const auto v = f.get("large_spoon_tilt_deg")) d.large_spoon_tilt_deg = v->between(0.0, 40.0);
  if (const auto v = f.get("resolution")) d.resolution = read_count(*v, 6, 512, "a whole number in [6, 512]");
}

void read_layout(const Field& f, DeviceLayoutDims& d) {
  f.allow_only({"box_width",
                "box_rear",
                "box_top",
                "floor_slope_deg",
                "hopper_side_slope_deg",
                "hopper_lane_width",
                "spoon_clearance",
                "guard_start_deg",
                "guard_end_deg",
                "separator_rear_drop",
                "separator_front_drop",
                "separator_cross_slope_deg",
                "rack_offset",
                "top_rack_width",
                "guide_clearance",
                "guide_reach_margin",
                "guide_rear_drop",
                "guide_top_run_length",
                "guide_entry_length",
                "guide_entry_flare",
                "carrying_width",
                "carrying_clearance",
                "carrying_lead_in_deg",
                "close_outlet_sides",
                "outlet_side_slope_deg",
                "cells"});
  if (const auto v = f.get("box_width")) d.box_width = v->positive();
  if (const auto v = f.get("box_rear")) d.box_rear = v->number();
  if (const auto v = f.get("box_top")) d.box_top = v->number();
  if (const auto v = f.get("floor_slope_deg")) d.floor_slope_deg = v->non_negative();
  if (const auto v = f.get("hopper_side_slope_deg")) d.hopper_side_slope_deg = v->between(0.0, 75.0);
  if (const auto v = f.get("hopper_lane_width")) d.hopper_lane_width = v->positive();
  if (const auto v = f.get("spoon_clearance")) d.spoon_clearance = v->positive();
  if (const auto v = f.get("guard_start_deg")) d.guard_start_deg = v->number();
  if (const auto v = f.get("guard_end_deg")) d.guard_end_deg = v->number();
  if (const auto v = f.get("separator_rear_drop")) d.separator_rear_drop = v->number();
  if (const auto v = f.get("separator_front_drop")) d.separator_front_drop = v->number();
  if (const auto v = f.get("separator_cross_slope_deg")) d.separator_cross_slope_deg = v->number();
  if (const auto v = f.get("guide_clearance")) d.guide_clearance = v->positive();
  if (const auto v = f.get("guide_reach_margin")) d.guide_reach_margin = v->non_negative();
  if (const auto v = f.get("guide_rear_drop")) d.guide_rear_drop = v->non_negative();
  if (const auto v = f.get("guide_top_run_length")) d.guide_top_run_length = v->non_negative();
  if (const auto v = f.get("guide_entry_length")) d.guide_entry_length = v->non_negative();
  if (const auto v = f.get("guide_entry_flare")) d.guide_entry_flare = v->non_negative();
  if (const auto v = f.get("rack_offset")) d.rack_offset = v->non_negative();
  if (const auto v = f.get("top_rack_width")) d.top_rack_width = v->non_negative();
  if (const auto v = f.get("carrying_width")) d.carrying_width = v->positive();
  if (const auto v = f.get("carrying_clearance")) d.carrying_clearance = v->positive();
  if (const auto v = f.get("carrying_lead_in_deg")) d.carrying_lead_in_deg = v->between(0.0, 75.0);
  if (const auto v = f.get("close_outlet_sides")) d.close_outlet_sides = v->boolean();
  if (const auto v = f.get("outlet_side_slope_deg")) d.outlet_side_slope_deg = v->between(0.0, 80.0);
  if (const auto v = f.get("cells")) d.cells = read_count(*v, 1, 1000, "a whole number in [1, 1000]");
}

void read_sensors(const Field& f, SensorSpec& s) {
  f.allow_only({"sample_interval", "outlet_z", "ground_z", "activity_zone", "bulk_density_zone", "clearing_zone",
                "bounds", "stages", "held_relative_speed"});
  if (const auto v = f.get("sample_interval")) s.sample_interval = v->positive();
  if (const auto v = f.get("held_relative_speed")) s.held_relative_speed = v->number();
  if (const auto v = f.get("outlet_z")) s.outlet_z = v->number();
  if (const auto v = f.get("ground_z")) s.ground_z = v->number();
  if (const auto v = f.get("activity_zone")) s.activity_zone = read_box3(*v);
  if (const auto v = f.get("clearing_zone")) s.clearing_zone = read_box3(*v);
  if (const auto v = f.get("bulk_density_zone")) s.bulk_density_zone = read_box3(*v);
  if (const auto v = f.get("bounds")) s.bounds = read_box3(*v);
  if (const auto st = f.get("stages")) {
    st->allow_only({"collect", "bridge", "carry", "complete"});
    if (const auto v = st->get("collect")) s.stages.collect = v->number();
    if (const auto v = st->get("bridge")) s.stages.bridge = v->number();
    if (const auto v = st->get("carry")) s.stages.carry = v->number();
    if (const auto v = st->get("complete")) s.stages.complete = v->number();
  }
}

}  // namespace

namespace {

// `build_parts: {material, parts: [seed_box, ...]}`: the static parts built from device.layout, the chain
// and the spoons (device_meshes), so one scene file describes a whole device variant and a calibration can
// vary its dimensions by --set. The meshes are in the world frame, as the generated OBJ files are.
void add_built_parts(const Field& f, const MeteringDevice& device, const SpoonAssemblyDims& spoon,
                     const DeviceLayoutDims& layout, Model& model, std::vector<MeshReport>& meshes) {
  f.allow_only({"material", "parts"});
  const Field material = f.at("material");
  const int material_id = read_material_name(material, model.materials);
  std::vector<int> clump_materials;
  for (const ClumpTemplate& t : model.templates) clump_materials.push_back(t.material);
  require_interactions(material, material_id, clump_materials, model.materials);
  DeviceMeshes built;
  try {
    built = device_meshes(*device.path, spoon, layout, "III", "I", "II");
  } catch (const std::invalid_argument& e) {
    f.fail(std::string("cannot build the parts from device.layout: ") + e.what());
  }
  const Field parts = f.at("parts");
  const std::vector<Field> names = parts.items();
  if (names.empty())
    parts.fail("expected a list of parts to build, e.g. [seed_box, chain_rack, seed_separator, carrying_box]");
  for (const Field& name : names) {
    const std::size_t which = name.choice({"seed_box", "chain_rack", "seed_separator", "carrying_box", "spoon_guides"});
    const TriangleMesh* meshes_by_name[] = {&built.seed_box, &built.chain_rack, &built.seed_separator,
                                            &built.carrying_box, &built.spoon_guides};
    KinematicPart part;
    part.name = name.text();
    for (const KinematicPart& p : model.parts)
      if (p.name == part.name) name.fail("a part named '" + part.name + "' exists already");
    part.material = material_id;
    part.mesh = *meshes_by_name[which];
    part.motion = std::make_shared<StaticMotion>(Pose{});
    MeshReport r;
    r.part = part.name;
    r.source = "device.build_parts (from device.layout)";
    r.vertices = part.mesh.vertices.size();
    r.triangles = part.mesh.triangles.size();
    const Bounds b = bounding_box(part.mesh);
    r.lo = b.lo;
    r.hi = b.hi;
    model.parts.push_back(std::move(part));
    meshes.push_back(r);
  }
}

}  // namespace

void read_device(const Field& f, const std::string& scene_dir, Model& model, std::vector<MeshReport>& meshes,
                 Scene& scene) {
  f.allow_only({"chain", "spoons", "forward_speed_ratio", "layout", "build_parts", "sensors"});
  DeviceSpec spec;
  if (const auto c = f.get("chain")) read_chain(*c, spec.chain);
  const Field spoons = f.at("spoons");
  spoons.allow_only({"count", "every_links", "first_link", "material", "mesh", "dimensions"});
  if (const auto v = spoons.get("count"))
    spec.spoons.count = read_count(*v, 1, 10000, "a whole number of assemblies >= 1");
  if (const auto v = spoons.get("every_links"))
    spec.spoons.every_links = read_count(*v, 1, 100000, "a whole number of links >= 1");
  if (const auto v = spoons.get("first_link")) spec.spoons.first_link = read_count(*v, 0, 100000, "a link number >= 0");
  const Field material = spoons.at("material");
  spec.spoons.material = read_material_name(material, model.materials);
  std::vector<int> clump_materials;
  for (const ClumpTemplate& t : model.templates) clump_materials.push_back(t.material);
  require_interactions(material, spec.spoons.material, clump_materials, model.materials);
  if (const auto d = spoons.get("dimensions")) read_spoon_dims(*d, spec.spoons.dims);
  MeshReport spoon_report;
  if (const auto m = spoons.get("mesh")) {
    spec.spoons.mesh = read_mesh_field(*m, scene_dir, spoon_report);
  } else {
    try {
      spec.spoons.mesh = spoon_assembly_mesh(spec.spoons.dims);
    } catch (const std::invalid_argument& e) {
      spoons.at("dimensions").fail(e.what());
    }
    spoon_report.source = "spoon_assembly_mesh (built in)";
  }
  if (const auto v = f.get("forward_speed_ratio")) spec.forward_speed_ratio = v->positive();
  DeviceLayoutDims layout;
  if (const auto l = f.get("layout")) read_layout(*l, layout);

  const std::size_t first_part = model.parts.size();
  try {
    scene.device = add_metering_device(spec, model);
  } catch (const std::invalid_argument& e) {
    // Name the key the problem is most likely in: spoon counts, or the chain for everything else.
    const std::string what = e.what();
    if (what.find("spoon assemblies") != std::string::npos) spoons.fail(what);
    if (f.has("chain")) f.at("chain").fail(what);
    f.fail(what);
  }
  for (std::size_t i = first_part; i < model.parts.size(); ++i) {
    MeshReport r = spoon_report;
    r.part = model.parts[i].name;
    r.vertices = model.parts[i].mesh.vertices.size();
    r.triangles = model.parts[i].mesh.triangles.size();
    const Bounds b = bounding_box(model.parts[i].mesh);
    r.lo = b.lo;
    r.hi = b.hi;
    meshes.push_back(r);
  }
  if (const auto b = f.get("build_parts")) {
    add_built_parts(*b, *scene.device, spec.spoons.dims, layout, model, meshes);
  } else if (const auto l = f.get("layout")) {
    scene.warnings.push_back(
        l->warning("sets the sensor zones only: the seed box, racks, separator and carrying box are the "
                   "scene's parts: meshes, not built from these dimensions. Add device.build_parts to build "
                   "them from device.layout"));
  }
  try {
    scene.sensors = default_sensor_spec(*scene.device, layout);
  } catch (const std::invalid_argument& e) {  // found by fuzz_scene: a sprocket renamed from II
    (f.has("chain") ? f.at("chain") : f)
        .fail(std::string("the metering sensors need sprockets named III (bottom), I (top rear) and II (top "
                          "front): ") +
              e.what());
  }
  if (const auto s = f.get("sensors")) {
    read_sensors(*s, scene.sensors);
    const StageCoordinates& c = scene.sensors.stages;
    if (!(c.collect < c.bridge && c.bridge < c.carry && c.carry < c.complete &&
          c.complete <= c.collect + scene.device->path->length()))
      s->fail("expected stage coordinates collect < bridge < carry < complete <= collect + chain length (" +
              std::to_string(scene.device->path->length()) + " m)");
  }
}

}  // namespace spudsim
