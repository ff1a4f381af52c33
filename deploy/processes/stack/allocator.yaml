process:
  name: allocator
components:
  - name: allocator
    type: allocator
    config:
      vehicle: ../../vehicles/firefly.yaml
