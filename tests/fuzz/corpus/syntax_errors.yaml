duration: [1.0
plant: {type: model, model: paper
  - x
 : y
"unterminated
