{
  "id": 100,
  "name": "ServeMaster",
  "comment": "The robot's top level (service-robot-ai ServeMaster): serving runs as long as the robot does",
  "masterPlan": true,
  "utilityThreshold": 0.1,
  "blackboard": [],
  "variables": [],
  "preCondition": null,
  "runtimeCondition": null,
  "entryPoints": [
    {
      "id": 101,
      "name": "",
      "comment": "",
      "task": "tasks.tsk#2",
      "state": 110,
      "plan": 100,
      "minCardinality": 0,
      "maxCardinality": 1,
      "successRequired": false
    }
  ],
  "states": [
    {
      "id": 110,
      "name": "Serve",
      "comment": "",
      "type": "State",
      "parentPlan": 100,
      "entryPoint": 101,
      "confAbstractPlanWrappers": [
        {
          "id": 1001,
          "name": "",
          "comment": "",
          "abstractPlan": "Serve.pml#200",
          "configuration": null
        }
      ],
      "variableBindings": [],
      "inTransitions": [],
      "outTransitions": []
    }
  ],
  "transitions": [],
  "synchronisations": []
}
