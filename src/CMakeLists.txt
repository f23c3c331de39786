# Compiled parts: only code that needs urdfdom, FCL, a device SDK or Python lives here, and the SAT cores
# (contact), compiled so that their intrinsics stay out of the headers.
# Each component directory adds its library and links it into the umbrella robossis::robossis.
robossis_add_area_subdirectories()
