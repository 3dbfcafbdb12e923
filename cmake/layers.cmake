# The layout's layers (docs/layout.md): a library may link only libraries of lower layers, so a newcomer can
# trust the table, and the drone's executable cannot pick up the simulator's or the segmenters' dependencies by
# accident. Checked when CMake configures: a link upwards, or sideways within a layer, stops the build.
set(SWOOP_LAYERS
    core=0
    geometry=1 codec=1 inference=1 zmq=1
    cloud=2 wire=2 curve=2
    io=3 segmentation=3 transport=3 foxglove=3 rosmsg=3 reference=3
    recording=4 bridge=4 grasp=4 sim=4 ros2=4
    camera=5 vision=5 eval=5
    sources=6)

function(swoop_check_layers)
  foreach(entry ${SWOOP_LAYERS})
    string(REPLACE "=" ";" pair ${entry})
    list(GET pair 0 lib)
    list(GET pair 1 layer)
    set(layer_of_${lib} ${layer})
  endforeach()
  get_property(libraries GLOBAL PROPERTY SWOOP_LIBRARIES)
  foreach(lib ${libraries})
    if(NOT DEFINED layer_of_${lib})
      message(FATAL_ERROR "swoop_${lib} has no layer: add it to SWOOP_LAYERS in cmake/layers.cmake and to the layout in docs/layout.md")
    endif()
    get_target_property(links swoop_${lib} LINK_LIBRARIES)
    foreach(link ${links})
      if(NOT link MATCHES "^swoop_(.+)$")
        continue()
      endif()
      set(other ${CMAKE_MATCH_1})  # the match is read after the if, which sets it
      if(DEFINED layer_of_${other})
        if(NOT layer_of_${other} LESS layer_of_${lib})
          message(FATAL_ERROR "swoop_${lib} (layer ${layer_of_${lib}}) links swoop_${other} (layer ${layer_of_${other}}): "
                              "a library may link only lower layers (cmake/layers.cmake)")
        endif()
      endif()
    endforeach()
  endforeach()
endfunction()
