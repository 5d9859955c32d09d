"""Names and units of the results layout that the file itself does not carry.

The layout is defined by src/io/results_writer.h (and io/device_results.h, io/impact_results.h for
/device and /impacts). Every dataset there has a "units" attribute, which this package reads from the
file; attributes cannot carry attributes, so the units of the numeric attributes live only in those
header comments, copied here.
"""

# The results layout this package reads, the newest it accepts: kResultsLayoutVersion in
# src/io/results_reader.h. Raise both together when the layout changes in a way an old reader would
# misread (results_writer.h says what each version changed).
LAYOUT_VERSION = 1

# The root attribute "format" of a spudsim results file.
FORMAT = "spudsim-results"

# Units of numeric attributes, by the group that holds them ("/" the root), from the writer's comments.
ATTRIBUTE_UNITS = {
    "/": {"dt": "s", "duration": "s", "output_interval": "s", "seed": "-", "scene_hash": "-",
          "format_version": "-"},
    "/device": {"chain_speed": "m/s", "forward_speed": "m/s", "spacing": "m", "theoretical_spacing": "m",
                "lost": "-"},
    "/impacts": {"speed_floor": "m/s"},
}

# The stages of a spoon passage, in the order of /device/passages/held's columns (device_results.h) and
# of summary.json's stage_totals.
STAGES = ("collecting", "bridging", "carrying", "throwing")

# The per-clump datasets of a frame (ClumpField in src/core/particle_state.h, those with in_frames).
CLUMP_FIELDS = ("id", "template_id", "position", "orientation", "velocity", "angular_velocity")
