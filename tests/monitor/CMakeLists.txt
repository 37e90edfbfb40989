# The monitor: its alarm rules (raising, escalating, clearing, the chi-square band, checkpoints).

# The alarm book reads checkpoint bytes: also run under ASan and UBSan (label sanitized).
set(suffusion_extra_labels sanitized)
suffusion_test(monitor_alarms_test unit SOURCES monitor_alarms_test.cpp LIBRARIES suffusion::monitor)

# Not in the asan preset: interposing malloc conflicts with the sanitizers' allocator.
if(NOT SUFFUSION_SANITIZE)
  set(suffusion_extra_labels)
  suffusion_test(monitor_alarms_alloc_test unit
                 SOURCES monitor_alarms_alloc_test.cpp ${suffusion_test_support}/allocation_counter.cpp
                 LIBRARIES suffusion::monitor)
endif()
