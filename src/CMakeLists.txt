# Compiled parts: only code that needs urdfdom, FCL, a device SDK or Python lives here.
# Each component directory adds its library and links it into the umbrella robossis::robossis.
robossis_add_area_subdirectories()
