{
  "id": 300,
  "name": "Transport",
  "comment": "Thesis Figure 12.5: search a cup of the colour, approach, pick up, carry to the destination, put down; losing the cup leads back to Search",
  "masterPlan": false,
  "utilityThreshold": 0.1,
  "blackboard": [],
  "variables": [],
  "preCondition": null,
  "runtimeCondition": null,
  "entryPoints": [
    {
      "id": 301,
      "name": "",
      "comment": "",
      "task": "tasks.tsk#2",
      "state": 310,
      "plan": 300,
      "minCardinality": 0,
      "maxCardinality": 1,
      "successRequired": false
    }
  ],
  "states": [
    {
      "id": 310,
      "name": "Search",
      "comment": "",
      "type": "State",
      "parentPlan": 300,
      "entryPoint": 301,
      "confAbstractPlanWrappers": [
        {
          "id": 1004,
          "name": "",
          "comment": "",
          "abstractPlan": "Search.beh#21",
          "configuration": null
        }
      ],
      "variableBindings": [],
      "inTransitions": [
        322,
        324,
        326,
        328
      ],
      "outTransitions": [
        320
      ]
    },
    {
      "id": 311,
      "name": "MoveClose",
      "comment": "",
      "type": "State",
      "parentPlan": 300,
      "entryPoint": null,
      "confAbstractPlanWrappers": [
        {
          "id": 1005,
          "name": "",
          "comment": "",
          "abstractPlan": "Move.beh#22",
          "configuration": {
            "name": "cfg",
            "parameters": {
              "goal": "cup"
            }
          }
        }
      ],
      "variableBindings": [],
      "inTransitions": [
        320
      ],
      "outTransitions": [
        321,
        322
      ]
    },
    {
      "id": 312,
      "name": "PickUp",
      "comment": "",
      "type": "State",
      "parentPlan": 300,
      "entryPoint": null,
      "confAbstractPlanWrappers": [
        {
          "id": 1006,
          "name": "",
          "comment": "",
          "abstractPlan": "Manipulate.beh#23",
          "configuration": {
            "name": "cfg",
            "parameters": {
              "action": "pickup"
            }
          }
        }
      ],
      "variableBindings": [],
      "inTransitions": [
        321
      ],
      "outTransitions": [
        323,
        324
      ]
    },
    {
      "id": 313,
      "name": "MoveDestination",
      "comment": "",
      "type": "State",
      "parentPlan": 300,
      "entryPoint": null,
      "confAbstractPlanWrappers": [
        {
          "id": 1007,
          "name": "",
          "comment": "",
          "abstractPlan": "Move.beh#22",
          "configuration": {
            "name": "cfg",
            "parameters": {
              "goal": "destination"
            }
          }
        }
      ],
      "variableBindings": [],
      "inTransitions": [
        323,
        329
      ],
      "outTransitions": [
        325,
        326
      ]
    },
    {
      "id": 314,
      "name": "PutDown",
      "comment": "",
      "type": "State",
      "parentPlan": 300,
      "entryPoint": null,
      "confAbstractPlanWrappers": [
        {
          "id": 1008,
          "name": "",
          "comment": "",
          "abstractPlan": "Manipulate.beh#23",
          "configuration": {
            "name": "cfg",
            "parameters": {
              "action": "putdown"
            }
          }
        }
      ],
      "variableBindings": [],
      "inTransitions": [
        325
      ],
      "outTransitions": [
        327,
        328,
        329
      ]
    },
    {
      "id": 315,
      "name": "Delivered",
      "comment": "",
      "type": "TerminalState",
      "parentPlan": 300,
      "entryPoint": null,
      "confAbstractPlanWrappers": [],
      "variableBindings": [],
      "inTransitions": [
        327
      ],
      "outTransitions": [],
      "success": true,
      "postCondition": null
    }
  ],
  "transitions": [
    {
      "id": 320,
      "name": "CupFound",
      "comment": "",
      "inState": 310,
      "outState": 311,
      "condition": "conditions.cnd#13",
      "synchronisation": null,
      "keyMapping": {
        "input": [],
        "output": []
      }
    },
    {
      "id": 321,
      "name": "CupInReach",
      "comment": "",
      "inState": 311,
      "outState": 312,
      "condition": "conditions.cnd#15",
      "synchronisation": null,
      "keyMapping": {
        "input": [],
        "output": []
      }
    },
    {
      "id": 322,
      "name": "CupLostApproaching",
      "comment": "",
      "inState": 311,
      "outState": 310,
      "condition": "conditions.cnd#14",
      "synchronisation": null,
      "keyMapping": {
        "input": [],
        "output": []
      }
    },
    {
      "id": 323,
      "name": "PickedUp",
      "comment": "",
      "inState": 312,
      "outState": 313,
      "condition": "conditions.cnd#16",
      "synchronisation": null,
      "keyMapping": {
        "input": [],
        "output": []
      }
    },
    {
      "id": 324,
      "name": "CupLostPickingUp",
      "comment": "",
      "inState": 312,
      "outState": 310,
      "condition": "conditions.cnd#14",
      "synchronisation": null,
      "keyMapping": {
        "input": [],
        "output": []
      }
    },
    {
      "id": 325,
      "name": "AtDestination",
      "comment": "",
      "inState": 313,
      "outState": 314,
      "condition": "conditions.cnd#17",
      "synchronisation": null,
      "keyMapping": {
        "input": [],
        "output": []
      }
    },
    {
      "id": 326,
      "name": "CupDroppedMoving",
      "comment": "",
      "inState": 313,
      "outState": 310,
      "condition": "conditions.cnd#19",
      "synchronisation": null,
      "keyMapping": {
        "input": [],
        "output": []
      }
    },
    {
      "id": 327,
      "name": "Completed",
      "comment": "",
      "inState": 314,
      "outState": 315,
      "condition": "conditions.cnd#18",
      "synchronisation": null,
      "keyMapping": {
        "input": [],
        "output": []
      }
    },
    {
      "id": 328,
      "name": "CupDroppedPuttingDown",
      "comment": "",
      "inState": 314,
      "outState": 310,
      "condition": "conditions.cnd#19",
      "synchronisation": null,
      "keyMapping": {
        "input": [],
        "output": []
      }
    },
    {
      "id": 329,
      "name": "AwayFromDestination",
      "comment": "",
      "inState": 314,
      "outState": 313,
      "condition": "conditions.cnd#9",
      "synchronisation": null,
      "keyMapping": {
        "input": [],
        "output": []
      }
    }
  ],
  "synchronisations": []
}
