/**
 * The operation model (thesis chapter 3 and section 6.1): vehicles, missions, elementary
 * tasks, the two kinds of time, and the {@link org.uavta.model.OperationModel} aggregate that
 * holds the state of an operation. Everything here except the aggregate is an immutable value.
 */
package org.uavta.model;
