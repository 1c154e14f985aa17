base: ..
free:
  controller.beta: {min: [10, 10, 10], max: [20, 20, 20]}
