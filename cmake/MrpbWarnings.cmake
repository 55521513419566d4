# mrpb_warnings(target): the project's warning set, applied per target so that
# third-party headers (Eigen, OMPL, Ipopt) are not held to it.
function(mrpb_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor>
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Wpedantic>)
endfunction()
