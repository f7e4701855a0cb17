# The self-tuning loop: move the tool up and down along z (the position controller named
# z_position, proportional until one is synthesized) while the IEKF identifies the z velocity
# response; once the model error is below the threshold, synthesize an ARF position controller
# from the model and use it for the next moves; the threshold then drops by 25 %, so the next
# synthesis comes only with a better model. The host runs the identification (model z,
# watching up_and_down) and the synthesis.
kind: program
name: self tuning z
description: Repeated moves along z, identification, ARF synthesis, and moves with the new controller.
skills:
  - name: up_and_down
    kind: state_graph
    description: Move up and down between two heights, with the controller z_position.
    parameters:
      threshold: {type: number, unit: m/s, default: 0.004, minimum: 0.0, maximum: 1.0,
                  description: "model error that triggers a synthesis"}
      speed: {type: number, unit: m/s, default: 0.2, minimum: 0.01, maximum: 1.0}
    initial: up
    states:
      up: {skill: move_to, values: {position: [0.45, 0.0, 0.40], controller: arf, arf: z_position,
                                    max_speed: $speed}}
      down: {skill: move_to, values: {position: [0.45, 0.0, 0.25], controller: arf, arf: z_position,
                                      max_speed: $speed}}
    transitions:
      - {source: up, event: done, target: down}
      - {source: down, event: done, target: up}
    monitors:
      - {kind: model_error_below, event: model_ok, model: z, threshold: $threshold}
    ends_on: [model_ok]
  - name: self_tuning
    kind: state_graph
    parameters:
      seconds: {type: number, unit: s, default: 60.0, minimum: 1.0, maximum: 3600.0}
    initial: observe
    states:
      observe: {skill: up_and_down}
      tune: {skill: tune_controller, values: {model: z, controller: z_position, u_max: 0.2}}
    transitions:
      - {source: observe, event: done, target: tune}
      - {source: tune, event: done, target: observe}
    monitors:
      - {kind: duration, event: enough, seconds: $seconds}
    ends_on: [enough]
root: {skill: self_tuning, values: {seconds: 60.0}}
timeout: 600
