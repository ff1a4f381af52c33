process:
  name: p
  components: [a, b
